//! The `Model` trait every FMU implements, and the variable table it fills in.
//!
//! A model file holds physics and its variable table only. Everything the FMI layer needs (get/set by
//! value reference, start values, range checks, the XML, the documentation, FMU-state serialization)
//! is derived from the table built here.

use crate::solver::Method;
use std::path::Path;

/// The default experiment written to modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    /// Output interval a master should use [s].
    pub step_size: f64,
}

/// A vehicle-dynamics model: physics plus its variable table.
///
/// Every quantity that evolves in time must be either a continuous state (`x`) or a variable in the
/// table (a `local` for internal discrete states), so that FMU state get/set/serialize captures it.
pub trait Model: Default + Clone + Send + 'static {
    /// FMI model identifier: the name of the .fmu and of its shared library.
    const IDENTIFIER: &'static str;
    /// One line for modelDescription.xml.
    const DESCRIPTION: &'static str;
    /// What the model is and its equations in words, for documentation/index.html.
    /// Paragraphs are separated by blank lines.
    const DOCUMENTATION: &'static str;
    /// Where the default parameter set comes from.
    const PARAMETER_SOURCE: &'static str;
    /// Number of continuous states integrated by fmi2DoStep.
    const STATES: usize;
    /// The continuous states in the order of `x`, as Model Exchange exposes them (one per state).
    const STATE_VARIABLES: &'static [StateVariable] = &[];
    /// The derivatives are affine in the states and inputs, and the outputs too (the linear ride
    /// models): one perturbation of each state and input then shows exactly which of them each
    /// derivative and output depends on, and the FMI layer lists just those in <ModelStructure>.
    /// Otherwise every derivative is declared to depend on every state and input, and every output
    /// on every state (and on the inputs its variable declares).
    const LINEAR: bool = false;
    /// For a nonlinear model, the states and Real inputs each derivative reads, in state order:
    /// whatever it changes with in some regime or for some parameter set, including the arguments
    /// of a switch it evaluates itself (the brake applied, the vehicle held at rest). They become the
    /// derivatives' dependencies in <ModelStructure>. None: every state and input (for a `LINEAR`
    /// model they are measured instead).
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = None;
    /// Number of event indicators `event_indicators` writes.
    const EVENT_INDICATORS: usize = 0;
    /// Default of the `solver_max_step` parameter [s].
    const MAX_STEP: f64 = 1e-3;
    /// Default of the `solver` parameter: the integrator inside fmi2DoStep.
    const SOLVER: Method = Method::Rk4;
    /// Default of the `solver_tolerance` parameter [1] (used by dopri5).
    const SOLVER_TOLERANCE: f64 = 1e-6;
    const EXPERIMENT: Experiment;
    /// Files shipped in the FMU's resources/ folder (name, content).
    const RESOURCES: &'static [(&'static str, &'static [u8])] = &[];

    /// The variable table, in value-reference order.
    fn variables() -> Vec<Variable<Self>>;

    /// Checks that involve several parameters (each variable's own range is checked on every set).
    /// Called before leaving initialization mode and after a tunable parameter changes.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }

    /// Reads data files from the unpacked resources/ folder, if the model ships any.
    fn load_resources(&mut self, _resources: Option<&Path>) -> Result<(), String> {
        Ok(())
    }

    /// Derives calculated parameters and cached constants from the parameters.
    fn update_parameters(&mut self) {}

    /// Sets the start of a simulation: the continuous state `x` (default: static equilibrium, all
    /// zero) and any discrete state the model keeps in table variables (an engaged gear, a
    /// controller's memory). Called whenever the start state is (re)computed during initialization.
    fn initialize(&mut self, x: &mut [f64]) {
        x.fill(0.0);
    }

    /// The first time after `t` [s] at which a signal generated inside the model (a built-in test
    /// road, a scenario) has a kink or a jump. Integration substeps end exactly there, so that RK4
    /// stays fourth order. Inputs set by the master only change at communication points. The answer
    /// may depend on parameters, inputs and discrete state, not on what `outputs` writes: the FMI
    /// layer reuses it until one of those changes.
    fn next_breakpoint(&self, _t: f64) -> Option<f64> {
        None
    }

    /// The event indicators z at time `t` [s] and state `x`, with inputs held: crossing functions of
    /// the thresholds the model switches on (a wheel spinning down to zero, the brake pressure reaching
    /// its limit, standstill). Whenever the sign (-, 0 or +) of one of them changes, the discrete logic
    /// runs at that instant: Co-Simulation locates the crossing inside its substep by bisection to the
    /// clock resolution, Model Exchange exposes z to the importer's root finder, and both then call
    /// `discrete_update`. So every decision `discrete_update` takes outside the breakpoints must
    /// change the sign of an indicator when its condition changes; the indicators may jump when the
    /// discrete state changes, and with inputs. Where an indicator is exactly 0 the decision must be
    /// the one of z <= 0 (FMI 2.0: events switch between the domains z > 0 and z <= 0), since a root
    /// finder may stop exactly there.
    fn event_indicators(&self, _t: f64, _x: &[f64], _z: &mut [f64]) {}

    /// dx/dt at time `t` [s], with inputs held at their current values.
    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]);

    /// Computes every output, calculated parameter and local from the state.
    fn outputs(&mut self, t: f64, x: &[f64]);

    /// `outputs`, for a model whose outputs compute dx/dt on the way: it also writes them to `dx`
    /// and returns true. The framework then takes them as the first stage of the next step that
    /// starts from this point unchanged, and for fmi2GetDerivatives, instead of evaluating the
    /// right-hand side once more. They must be bit for bit those of `derivatives(t, x, dx)`
    /// (`state_variables_are_the_states` checks every model).
    fn outputs_and_derivatives(&mut self, t: f64, x: &[f64], _dx: &mut [f64]) -> bool {
        self.outputs(t, x);
        false
    }

    /// After every accepted integration step (each Co-Simulation substep, each Model Exchange
    /// fmi2CompletedIntegratorStep): memory that only speeds up later evaluations, such as an
    /// iteration's warm start. Never a discrete decision: those belong in `discrete_update`.
    fn completed_step(&mut self, _t: f64, _x: &[f64]) {}

    /// For a `LINEAR` model whose derivatives are x' = A x + g(t) with A fixed by the parameters:
    /// A x, the derivatives with nothing but the states acting (no input, no built-in signal), and
    /// true. Where the forcing g is held (`forcing_held`), a Co-Simulation RK4 substep of one
    /// solver_max_step then takes one product with the RK4 transition matrix instead of four
    /// evaluations (`solver::LinearRk4`). False (the default): RK4 runs stage by stage.
    fn unforced_derivatives(&self, _x: &[f64], _dx: &mut [f64]) -> bool {
        false
    }

    /// For a model with `unforced_derivatives`: whether its forcing g(t) = f(t, 0) is the same, bit for
    /// bit, at every t in the open interval (start, end) [s]. Inputs are held over a step, so it is
    /// where no built-in signal (a test road) varies.
    fn forcing_held(&self, _start: f64, _end: f64) -> bool {
        false
    }

    /// An upper estimate of the fastest decay rate [1/s] of the dynamics at (t, x), the largest
    /// |eigenvalue| of their stiff part. Co-Simulation's RK4 splits a substep into equal parts of at
    /// most `solver::STIFF_RATE_STEP` / rate, so that a model stiff only in some regime (a wheel's
    /// spin at low speed) takes long substeps elsewhere. A function of the time, states, inputs,
    /// parameters and discrete state alone, so that a run restored from an FMU state splits alike.
    /// None (the default): the substep clock alone sets the substeps, at no cost per substep.
    fn stiffness(&self, _t: f64, _x: &[f64]) -> Option<f64> {
        None
    }

    /// Discrete logic at an instant: every breakpoint (a sample instant, the end of a shift delay) and
    /// every sign change of an event indicator (a wheel locking, a shift request). It may run more
    /// than once at an instant and must then decide the same. In Co-Simulation
    /// it runs at the end of the substep that reaches the instant, so outputs there show its result.
    fn discrete_update(&mut self, _t: f64, _x: &mut [f64]) {}

    /// Discrete logic that reads the master's inputs at a breakpoint `t` (a sampled controller):
    /// called once the inputs valid from `t` on are set, after `discrete_update` at `t`: at the
    /// start of the fmi2DoStep that begins at `t` (or inside a step, at once), or in event mode.
    fn sample_inputs(&mut self, _t: f64) {}
}

/// What one derivative reads: the union of groups of state and Real input names, so that models
/// share groups instead of copying lists (`Model::DERIVATIVE_DEPENDENCIES`).
pub type Reads = &'static [&'static [&'static str]];

/// A continuous state `x[i]` as a variable, with its derivative `der(name)`, for Model Exchange.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateVariable {
    /// Name of the state variable. A Real output or local of this name must equal `x[i]` after
    /// `outputs`; if the table has none, the framework adds a local that reads `x[i]`.
    pub name: &'static str,
    pub unit: &'static str,
    /// Name of the derivative variable: `der(name)`.
    pub derivative_name: &'static str,
    /// Unit of the derivative (unit per second, as named in units.rs).
    pub derivative_unit: &'static str,
    pub description: &'static str,
    /// Description of the derivative variable: "Time derivative of `name`".
    pub derivative_description: &'static str,
    /// Typical magnitude [unit], for the importer's error control (fmi2GetNominalsOfContinuousStates
    /// and the `nominal` attribute): 1 for the SI quantities of order one, more for a pressure in Pa.
    pub nominal: f64,
}

/// A [`StateVariable`] named `$name`, with its derivative named `der($name)`, of nominal
/// magnitude 1 unless given.
///
/// ```ignore
/// vdfmu::state_variable!("body_displacement", "m", "m/s", "Body displacement from static equilibrium, up positive")
/// vdfmu::state_variable!("modulated_brake_pressure", "Pa", "Pa/s", "Brake pressure", nominal = 1e6)
/// ```
#[macro_export]
macro_rules! state_variable {
    ($name:literal, $unit:literal, $derivative_unit:literal, $description:literal) => {
        $crate::state_variable!($name, $unit, $derivative_unit, $description, nominal = 1.0)
    };
    ($name:literal, $unit:literal, $derivative_unit:literal, $description:literal, nominal = $nominal:expr) => {
        $crate::model::StateVariable {
            name: $name,
            unit: $unit,
            derivative_name: concat!("der(", $name, ")"),
            derivative_unit: $derivative_unit,
            description: $description,
            derivative_description: concat!("Time derivative of ", $name),
            nominal: $nominal,
        }
    };
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// The FMI type of a variable and its start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
    Enumeration { value: i32, kind: &'static EnumType },
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) | Value::Enumeration { .. } => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }
}

/// An FMI enumeration type: `items[i]` has the value `i + 1`.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumType {
    pub name: &'static str,
    pub items: &'static [(&'static str, &'static str)],
}

/// Physical range of a Real variable; checked on every set, written as min/max to the XML.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Range {
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The minimum itself is not physical (masses, stiffnesses).
    pub exclusive_min: bool,
}

impl Range {
    /// Why `value` is outside the range, if it is.
    pub fn violation(&self, value: f64) -> Option<String> {
        if !value.is_finite() {
            return Some("is not finite".into());
        }
        match (self.min, self.max) {
            (Some(min), _) if self.exclusive_min && value <= min => Some(format!("must be > {min:?}")),
            (Some(min), _) if value < min => Some(format!("must be >= {min:?}")),
            (_, Some(max)) if value > max => Some(format!("must be <= {max:?}")),
            _ => None,
        }
    }
}

/// Everything about a variable except how to reach it: what the XML, the documentation and the
/// command line show.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Value,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub range: Range,
    /// Inputs (by name) this output depends on directly, without integration.
    pub dependencies: Vec<&'static str>,
    /// For the derivative of a continuous state: the value reference of the state variable.
    pub derivative_of: Option<usize>,
    /// Typical magnitude of a continuous state, if not 1 (the XML's `nominal`).
    pub nominal: Option<f64>,
    /// For an output or a derivative: the continuous states it depends on (value references of the
    /// state variables), where known exactly (`Model::LINEAR`); None: every state.
    pub state_dependencies: Option<Vec<usize>>,
}

impl VariableSpec {
    /// Whether the variable has a start value in the XML (initial = exact).
    pub fn has_start(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

/// Field access through the simulation data `D` (the framework wraps model fields into it).
pub type Field<D, T> = Box<dyn for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync>;

/// How the FMI layer reaches a variable's value inside `D`.
pub enum Access<D> {
    Real(Field<D, f64>),
    Integer(Field<D, i32>),
    Boolean(Field<D, bool>),
    String(Field<D, String>),
    Enumeration(Box<dyn for<'a> Fn(&'a mut D) -> &'a mut (dyn EnumValue + 'a) + Send + Sync>),
}

impl<D: 'static> Access<D> {
    /// The same access one level deeper: `outer` leads from `P` to the `D` this access reads.
    pub fn lift<P: 'static>(self, outer: impl Lens<P, D>) -> Access<P> {
        match self {
            Access::Real(f) => Access::Real(Box::new(move |p| f(outer(p)))),
            Access::Integer(f) => Access::Integer(Box::new(move |p| f(outer(p)))),
            Access::Boolean(f) => Access::Boolean(Box::new(move |p| f(outer(p)))),
            Access::String(f) => Access::String(Box::new(move |p| f(outer(p)))),
            Access::Enumeration(f) => Access::Enumeration(Box::new(move |p| f(outer(p)))),
        }
    }
}

/// Leads from a container `P` to a part `D` of it: how variable groups shared by several models are
/// placed inside each model. A lens is a field path (`|m| &mut m.corner.road`): it leads to the same
/// place in every value, never through an enum variant or an index chosen at run time, because the
/// FMI layer reads Real fields at the offset their accessor gives (`fmi2::info::RealSlot`).
pub trait Lens<P, D>: for<'a> Fn(&'a mut P) -> &'a mut D + Clone + Send + Sync + 'static {}
impl<P, D, F> Lens<P, D> for F where F: for<'a> Fn(&'a mut P) -> &'a mut D + Clone + Send + Sync + 'static {}

/// A Rust enum used as an FMI enumeration (implemented by [`fmi_enum!`](crate::fmi_enum)).
pub trait EnumValue {
    fn index(&self) -> i32;
    /// Sets the value from its FMI index; false if the index names no item.
    fn set_index(&mut self, index: i32) -> bool;
}

/// A value type a variable can have.
pub trait Scalar: Sized + 'static {
    fn start_value(&self) -> Value;
    fn access<D: 'static>(field: Field<D, Self>) -> Access<D>;
}

impl Scalar for f64 {
    fn start_value(&self) -> Value {
        Value::Real(*self)
    }
    fn access<D: 'static>(field: Field<D, Self>) -> Access<D> {
        Access::Real(field)
    }
}

impl Scalar for i32 {
    fn start_value(&self) -> Value {
        Value::Integer(*self)
    }
    fn access<D: 'static>(field: Field<D, Self>) -> Access<D> {
        Access::Integer(field)
    }
}

impl Scalar for bool {
    fn start_value(&self) -> Value {
        Value::Boolean(*self)
    }
    fn access<D: 'static>(field: Field<D, Self>) -> Access<D> {
        Access::Boolean(field)
    }
}

impl Scalar for String {
    fn start_value(&self) -> Value {
        Value::String(self.clone())
    }
    fn access<D: 'static>(field: Field<D, Self>) -> Access<D> {
        Access::String(field)
    }
}

/// One row of the variable table: its description plus how to reach its value in a `D`.
pub struct Variable<D> {
    pub spec: VariableSpec,
    pub access: Access<D>,
}

impl<D: 'static> Variable<D> {
    fn new<T: Scalar>(
        name: &'static str,
        causality: Causality,
        variability: Variability,
        start: T,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        let variability = match (start.start_value(), variability) {
            (Value::Real(_), v) => v,
            (_, Variability::Continuous) => Variability::Discrete,
            (_, v) => v,
        };
        let spec = VariableSpec {
            name,
            description: "",
            causality,
            variability,
            start: start.start_value(),
            unit: None,
            display_unit: None,
            range: Range::default(),
            dependencies: Vec::new(),
            derivative_of: None,
            nominal: None,
            state_dependencies: None,
        };
        Variable { spec, access: T::access(Box::new(field)) }
    }

    /// A fixed parameter (set before initialization only; `.tunable()` to allow changes during simulation).
    pub fn parameter<T: Scalar>(
        name: &'static str,
        start: T,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(name, Causality::Parameter, Variability::Fixed, start, field)
    }

    /// An input, held constant over each communication step.
    pub fn input<T: Scalar>(
        name: &'static str,
        start: T,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(name, Causality::Input, Variability::Continuous, start, field)
    }

    /// An output; by default it depends on the states only (`.depends_on` lists direct feedthrough).
    pub fn output<T: Scalar + Default>(
        name: &'static str,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(name, Causality::Output, Variability::Continuous, T::default(), field)
    }

    /// A parameter the model computes from other parameters.
    pub fn calculated<T: Scalar + Default>(
        name: &'static str,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(name, Causality::CalculatedParameter, Variability::Fixed, T::default(), field)
    }

    /// An internal variable exposed for inspection (internal discrete states live here).
    pub fn local<T: Scalar + Default>(
        name: &'static str,
        field: impl for<'a> Fn(&'a mut D) -> &'a mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(name, Causality::Local, Variability::Continuous, T::default(), field)
    }

    pub fn describe(mut self, description: &'static str) -> Self {
        self.spec.description = description;
        self
    }

    pub fn unit(mut self, unit: &'static str) -> Self {
        self.spec.unit = Some(unit);
        self
    }

    /// The unit a tool should show by default (one of the unit's display units).
    pub fn display(mut self, display_unit: &'static str) -> Self {
        self.spec.display_unit = Some(display_unit);
        self
    }

    /// A Real that changes only in the discrete logic (a discrete state).
    pub fn discrete(mut self) -> Self {
        self.spec.variability = Variability::Discrete;
        self
    }

    pub fn tunable(mut self) -> Self {
        self.spec.variability = Variability::Tunable;
        self
    }

    /// Strictly positive (masses, stiffnesses, lengths).
    pub fn positive(mut self) -> Self {
        self.spec.range = Range { min: Some(0.0), exclusive_min: true, ..self.spec.range };
        self
    }

    /// Zero or more (damping).
    pub fn non_negative(self) -> Self {
        self.min(0.0)
    }

    pub fn min(mut self, min: f64) -> Self {
        self.spec.range = Range { min: Some(min), exclusive_min: false, ..self.spec.range };
        self
    }

    pub fn max(mut self, max: f64) -> Self {
        self.spec.range.max = Some(max);
        self
    }

    /// Inputs (by name) that feed this output directly.
    pub fn depends_on(mut self, inputs: &[&'static str]) -> Self {
        self.spec.dependencies = inputs.to_vec();
        self
    }

    /// The same variable one level deeper, for variable groups shared by several models.
    pub fn lift<P: 'static>(self, outer: impl Lens<P, D>) -> Variable<P> {
        Variable { spec: self.spec, access: self.access.lift(outer) }
    }
}

/// Declares a Rust enum usable as an FMI enumeration parameter or variable.
///
/// ```ignore
/// vdfmu::fmi_enum! {
///     /// Built-in road shapes.
///     pub enum TestRoad: "TestRoad" {
///         External = "external", "road from the inputs only",
///         Bump = "bump", "half-sine bump",
///     }
/// }
/// ```
#[macro_export]
macro_rules! fmi_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident : $type_name:literal {
            $( $(#[$item_meta:meta])* $item:ident = $item_name:literal, $item_doc:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis enum $name { $( $(#[$item_meta])* $item ),+ }

        impl $name {
            const ALL: &'static [$name] = &[$($name::$item),+];
            /// The FMI type declaration of this enumeration.
            pub const TYPE: $crate::model::EnumType = $crate::model::EnumType {
                name: $type_name,
                items: &[$(($item_name, $item_doc)),+],
            };
        }

        impl $crate::model::EnumValue for $name {
            fn index(&self) -> i32 {
                Self::ALL.iter().position(|item| item == self).map_or(0, |i| i as i32 + 1)
            }
            fn set_index(&mut self, index: i32) -> bool {
                match usize::try_from(index - 1).ok().and_then(|i| Self::ALL.get(i)) {
                    Some(item) => {
                        *self = *item;
                        true
                    }
                    None => false,
                }
            }
        }

        impl $crate::model::Scalar for $name {
            fn start_value(&self) -> $crate::model::Value {
                $crate::model::Value::Enumeration {
                    value: $crate::model::EnumValue::index(self),
                    kind: &Self::TYPE,
                }
            }
            fn access<D: 'static>(field: $crate::model::Field<D, Self>) -> $crate::model::Access<D> {
                $crate::model::Access::Enumeration(Box::new(move |d| field(d) as &mut dyn $crate::model::EnumValue))
            }
        }
    };
}
