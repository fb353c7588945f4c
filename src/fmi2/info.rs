//! The runtime's view of one model: its interface, how to reach each variable, its GUID and XML.

use super::Snapshot;
use crate::description::{self, Guid};
use crate::interface::Interface;
use crate::model::{Access, Model, StateVariable, Variable};
use std::sync::{Arc, Mutex, OnceLock};

/// Everything the FMI layer needs about model `M`, built once per process.
pub struct ModelInfo<M> {
    pub interface: Interface,
    pub access: Vec<crate::model::Access<Snapshot<M>>>,
    /// Where fmi2GetReal finds each variable (index = value reference).
    pub real_slots: Vec<RealSlot>,
    /// The byte offset of each [`RealSlot::Inline`] variable in the snapshot, [`NOT_INLINE`] for
    /// every other (index = value reference): the one word per value fmi2GetReal's loop looks at.
    pub inline_offsets: Vec<u32>,
    pub guid: Guid,
}

impl<M: Model> ModelInfo<M> {
    /// The table, with the GUID of its interface.
    pub fn new() -> Self {
        Self::with_guid(description::guid)
    }

    /// The table, with the GUID `guid` gives for its interface (a GUID computed before for the same
    /// model, or `description::guid`).
    pub fn with_guid(guid: impl FnOnce(&Interface) -> Guid) -> Self {
        let mut variables: Vec<Variable<Snapshot<M>>> =
            M::variables().into_iter().map(|v| v.lift(Snapshot::model_mut)).collect();
        variables.extend(Snapshot::<M>::framework_variables());
        let (states, state_references) = state_variables::<M>(&mut variables);
        variables.extend(states);
        if M::LINEAR {
            super::structure::measure::<M>(&mut variables, &state_references);
        } else if let Some(dependencies) = M::DERIVATIVE_DEPENDENCIES {
            super::structure::declare(&mut variables, &state_references, dependencies);
        }
        let (specs, access) = variables.into_iter().map(|v| (v.spec, v.access)).unzip();
        let interface = Interface {
            identifier: M::IDENTIFIER,
            description: M::DESCRIPTION,
            documentation: M::DOCUMENTATION,
            parameter_source: M::PARAMETER_SOURCE,
            experiment: M::EXPERIMENT,
            resources: M::RESOURCES,
            states: M::STATES,
            event_indicators: M::EVENT_INDICATORS,
            variables: specs,
        };
        let guid = guid(&interface);
        let mut info =
            ModelInfo { interface, access, real_slots: Vec::new(), inline_offsets: Vec::new(), guid };
        info.real_slots = real_slots(&info);
        info.inline_offsets = info.real_slots.iter().map(|slot| slot.inline_offset()).collect();
        info
    }
}

/// How fmi2GetReal reaches a variable: the hot path of every master reads many Reals after every
/// step, and a lifted accessor is a chain of boxed closures, one per level of nesting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RealSlot {
    /// An `f64` at this byte offset inside the [`Snapshot`].
    Inline(usize),
    /// A derivative `der(x)`: computed on demand, then read through its accessor.
    Derivative,
    /// The continuous state `Snapshot::x[i]`.
    State(usize),
    /// Stored elsewhere outside the snapshot's own memory: read through the accessor.
    Accessor,
    /// Not a Real.
    NotReal,
}

/// [`ModelInfo::inline_offsets`] of a variable that is not [`RealSlot::Inline`].
pub const NOT_INLINE: u32 = u32::MAX;

impl RealSlot {
    /// The offset as [`ModelInfo::inline_offsets`] holds it.
    fn inline_offset(self) -> u32 {
        match self {
            // A snapshot is far smaller than 4 GiB: every offset fits, below the marker (one that
            // did not would be read through `real_slots`).
            RealSlot::Inline(offset) => {
                u32::try_from(offset).ok().filter(|&o| o != NOT_INLINE).unwrap_or(NOT_INLINE)
            }
            _ => NOT_INLINE,
        }
    }
}

/// The [`RealSlot`] of every variable, found by applying each accessor to a probe snapshot.
///
/// An accessor is a field path ([`crate::model::Lens`]): it leads to the same place in every value of
/// the type, so the offset it gives in the probe is the offset in every snapshot. A place outside
/// the probe's own bytes (behind a `Vec` or `Box`) is not an offset of the type: inside the state
/// vector `Snapshot::x` it is that state's index, elsewhere it stays an accessor; so does any offset
/// at which the probe does not read back the distinct value written through the accessor (two
/// variables on one place).
fn real_slots<M: Model>(info: &ModelInfo<M>) -> Vec<RealSlot> {
    let mut probe = Snapshot::at_start(info);
    let start = std::ptr::addr_of!(probe) as usize;
    let end = start + std::mem::size_of::<Snapshot<M>>();
    let mut slots: Vec<RealSlot> = info
        .interface
        .variables
        .iter()
        .zip(&info.access)
        .map(|(spec, access)| match access {
            _ if spec.derivative_of.is_some() => RealSlot::Derivative,
            Access::Real(field) => {
                let place = std::ptr::from_mut(field(&mut probe)) as usize;
                let states = probe.x.as_ptr_range();
                if place >= start && place + std::mem::size_of::<f64>() <= end {
                    RealSlot::Inline(place - start)
                } else if (states.start as usize..states.end as usize).contains(&place) {
                    RealSlot::State((place - states.start as usize) / std::mem::size_of::<f64>())
                } else {
                    RealSlot::Accessor
                }
            }
            _ => RealSlot::NotReal,
        })
        .collect();
    let marker = |index: usize| index as f64 + 0.5;
    for (index, access) in info.access.iter().enumerate() {
        if let (RealSlot::Inline(_), Access::Real(field)) = (slots[index], access) {
            *field(&mut probe) = marker(index);
        }
    }
    for (index, slot) in slots.iter_mut().enumerate() {
        if let RealSlot::Inline(offset) = *slot {
            // SAFETY: in bounds of `probe` (checked above), and the place of an f64 field.
            let read = unsafe { std::ptr::from_ref(&probe).cast::<u8>().add(offset).cast::<f64>().read() };
            if read != marker(index) {
                *slot = RealSlot::Accessor;
            }
        }
    }
    slots
}

/// The variables Model Exchange needs beyond the table: a local for each state the table does not
/// already hold under the state's name, then the derivative `der(name)` of every state. Each state
/// variable gets the state's nominal. Also returns the value references of the state variables.
fn state_variables<M: Model>(
    table: &mut [Variable<Snapshot<M>>],
) -> (Vec<Variable<Snapshot<M>>>, Vec<usize>) {
    let mut added = Vec::new();
    let mut references = Vec::new();
    let nominal = |state: &StateVariable| (state.nominal != 1.0).then_some(state.nominal);
    for (i, state) in M::STATE_VARIABLES.iter().enumerate() {
        match table.iter().position(|v| v.spec.name == state.name) {
            Some(vr) => {
                table[vr].spec.nominal = nominal(state);
                references.push(vr);
            }
            None => {
                references.push(table.len() + added.len());
                let mut variable = Variable::local(state.name, move |s: &mut Snapshot<M>| &mut s.x[i])
                    .unit(state.unit)
                    .describe(state.description);
                variable.spec.nominal = nominal(state);
                added.push(variable);
            }
        }
    }
    for (i, (state, &vr)) in M::STATE_VARIABLES.iter().zip(&references).enumerate() {
        let mut derivative = Variable::local(state.derivative_name, move |s: &mut Snapshot<M>| &mut s.dx[i])
            .unit(state.derivative_unit)
            .describe(state.derivative_description);
        derivative.spec.derivative_of = Some(vr);
        added.push(derivative);
    }
    (added, references)
}

/// A model's [`ModelInfo`] shared by its live instances: built by the first, freed with the last, so
/// that unloading the library after the last fmi2FreeInstance leaves nothing allocated. The GUID,
/// which takes generating the model description, is computed once per process and kept inline: a
/// master that instantiates one instance after another (a parameter study) pays for it once.
pub struct SharedInfo<M> {
    info: Mutex<Option<Arc<ModelInfo<M>>>>,
    guid: OnceLock<Guid>,
}

impl<M: Model> SharedInfo<M> {
    pub const fn new() -> Self {
        SharedInfo { info: Mutex::new(None), guid: OnceLock::new() }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<Arc<ModelInfo<M>>>> {
        self.info.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The live table, or a new one if no instance holds it.
    pub fn get(&self) -> Arc<ModelInfo<M>> {
        let guid = |interface: &Interface| *self.guid.get_or_init(|| description::guid(interface));
        Arc::clone(self.lock().get_or_insert_with(|| Arc::new(ModelInfo::with_guid(guid))))
    }

    /// Frees the table once no instance holds it any more (called after an instance is freed).
    pub fn release(&self) {
        let mut shared = self.lock();
        if shared.as_ref().is_some_and(|info| Arc::strong_count(info) == 1) {
            *shared = None;
        }
    }
}

impl<M: Model> Default for ModelInfo<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Default for SharedInfo<M> {
    fn default() -> Self {
        Self::new()
    }
}
