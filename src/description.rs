//! modelDescription.xml, generated from the interface with serde + quick-xml.
//!
//! The GUID is a hash of the XML written with an empty GUID, so it changes exactly when the interface
//! changes. No generation date is written: the file is a pure function of the interface, which keeps
//! the committed copies in modelDescription/ reproducible.

use crate::interface::{Interface, LOG_CATEGORIES};
use crate::model::{Causality, EnumType, Value, Variability, VariableSpec};
use crate::units;
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@license")]
    license: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "ModelExchange")]
    model_exchange: ModelExchange<'a>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct ModelExchange<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_callbacks: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_callbacks: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitElement>,
}

#[derive(Serialize)]
struct UnitElement {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display: Vec<DisplayUnitElement>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(value: &i32) -> bool {
    *value == 0
}

#[derive(Serialize)]
struct DisplayUnitElement {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleType>,
}

#[derive(Serialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "Enumeration")]
    enumeration: EnumerationElement,
}

#[derive(Serialize)]
struct EnumerationElement {
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct Item {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@value")]
    value: usize,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    value_reference: usize,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    kind: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real {
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
        unit: Option<&'static str>,
        #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
        display_unit: Option<&'static str>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<String>,
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<String>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<String>,
        #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
        nominal: Option<String>,
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
        derivative: Option<usize>,
    },
    Integer {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<i32>,
    },
    Boolean {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<bool>,
    },
    String {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<String>,
    },
    Enumeration {
        #[serde(rename = "@declaredType")]
        declared_type: &'static str,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<i32>,
    },
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// Shortest text that reads back as the same double.
pub fn real_text(value: f64) -> String {
    format!("{value:?}")
}

/// A GUID in its text form `{8-4-4-4-12}`: 38 ASCII bytes held inline, so that an FMU can keep its
/// own for as long as its library is loaded without a heap allocation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Guid([u8; 38]);

impl Guid {
    pub fn as_str(&self) -> &str {
        // Only ASCII hex digits, braces and dashes are ever stored.
        std::str::from_utf8(&self.0).unwrap_or_default()
    }
}

impl std::fmt::Display for Guid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The GUID of an interface: the hash of its XML without the GUID.
pub fn guid(interface: &Interface) -> Guid {
    guid_of(&xml(interface, ""))
}

/// The modelDescription.xml of an interface with its GUID.
pub fn model_description(interface: &Interface, guid: Guid) -> String {
    xml(interface, guid.as_str())
}

/// 128-bit FNV-1a of the text, formatted like a UUID.
fn guid_of(text: &str) -> Guid {
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    const HEX: &[u8; 16] = b"0123456789abcdef";
    let hash = text
        .bytes()
        .fold(0x6c62272e07bb014262b821756295c58d_u128, |h, b| (h ^ u128::from(b)).wrapping_mul(PRIME));
    let mut text = [b'-'; 38];
    (text[0], text[37]) = (b'{', b'}');
    let digits = (1..37).filter(|&i| ![9, 14, 19, 24].contains(&i));
    for (k, i) in digits.enumerate() {
        text[i] = HEX[((hash >> (124 - 4 * k)) & 0xf) as usize];
    }
    Guid(text)
}

fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(variability: Variability) -> &'static str {
    match variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The `initial` attribute FMI 2.0 requires for each causality (inputs have none).
fn initial_of(var: &VariableSpec) -> Option<&'static str> {
    match var.causality {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output | Causality::CalculatedParameter | Causality::Local => Some("calculated"),
    }
}

fn type_element(var: &VariableSpec) -> TypeElement {
    let with_start = var.has_start();
    match &var.start {
        Value::Real(start) => TypeElement::Real {
            unit: var.unit,
            display_unit: var.display_unit,
            start: with_start.then(|| real_text(*start)),
            min: var.range.min.map(real_text),
            max: var.range.max.map(real_text),
            nominal: var.nominal.map(real_text),
            derivative: var.derivative_of.map(|vr| vr + 1),
        },
        Value::Integer(start) => TypeElement::Integer { start: with_start.then_some(*start) },
        Value::Boolean(start) => TypeElement::Boolean { start: with_start.then_some(*start) },
        Value::String(start) => TypeElement::String { start: with_start.then(|| start.clone()) },
        Value::Enumeration { value, kind } => {
            TypeElement::Enumeration { declared_type: kind.name, start: with_start.then_some(*value) }
        }
    }
}

fn unit_element(name: &str) -> UnitElement {
    let unit = units::lookup(name).unwrap_or_else(|| panic!("unit {name} is not in units.rs"));
    let b = unit.base;
    UnitElement {
        name: unit.name,
        base: BaseUnit { kg: b.kg, m: b.m, s: b.s, rad: b.rad },
        display: unit
            .display
            .iter()
            .map(|d| DisplayUnitElement {
                name: d.name,
                factor: real_text(d.factor),
                offset: (d.offset != 0.0).then(|| real_text(d.offset)),
            })
            .collect(),
    }
}

fn enum_types(interface: &Interface) -> Vec<&'static EnumType> {
    let mut kinds: Vec<&'static EnumType> = Vec::new();
    for var in &interface.variables {
        if let Value::Enumeration { kind, .. } = var.start {
            if !kinds.iter().any(|k| k.name == kind.name) {
                kinds.push(kind);
            }
        }
    }
    kinds
}

fn model_structure(interface: &Interface) -> ModelStructure {
    let index =
        |name: &str| interface.value_reference(name).expect("dependency checked by Interface::check") + 1;
    let states: Vec<usize> = interface.variables.iter().filter_map(|v| v.derivative_of).collect();
    // The knowns an unknown depends on (FMI 2.0 section 2.2.8: inputs and, for Model Exchange,
    // continuous states), as 1-based indices: the inputs it names and the states it depends on.
    let known = |v: &VariableSpec| {
        let on_states = v.state_dependencies.as_deref().unwrap_or(&states);
        let mut deps: Vec<usize> = v.dependencies.iter().map(|d| index(d)).collect();
        deps.extend(on_states.iter().map(|vr| vr + 1));
        deps.sort_unstable();
        deps.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
    };
    let outputs: Vec<Unknown> = interface
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| Unknown { index: i + 1, dependencies: Some(known(v)) })
        .collect();
    // Derivatives depend on the states and inputs: as measured for a linear model or declared by a
    // nonlinear one, otherwise on all of them (no dependencies attribute).
    let derivatives: Vec<Unknown> = interface
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.derivative_of.is_some())
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: v.state_dependencies.is_some().then(|| known(v)),
        })
        .collect();
    // Outputs, calculated parameters, states and derivatives, all with initial="calculated", by index.
    let initial: Vec<Unknown> = interface
        .variables
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            matches!(v.causality, Causality::Output | Causality::CalculatedParameter)
                || v.derivative_of.is_some()
                || states.contains(i)
        })
        .map(|(i, _)| Unknown { index: i + 1, dependencies: None })
        .collect();
    ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
        derivatives: (!derivatives.is_empty()).then_some(Unknowns { unknowns: derivatives }),
        initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
    }
}

fn xml(interface: &Interface, guid: &str) -> String {
    let mut unit_names: Vec<&str> = interface.variables.iter().filter_map(|v| v.unit).collect();
    unit_names.sort_unstable();
    unit_names.dedup();
    let kinds = enum_types(interface);
    let experiment = interface.experiment;
    let document = FmiModelDescription {
        fmi_version: "2.0",
        model_name: interface.identifier,
        guid,
        description: interface.description,
        author: "vdfmu developers",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT",
        generation_tool: format!("vdfmu {}", env!("CARGO_PKG_VERSION")),
        naming: "flat",
        event_indicators: interface.event_indicators as u32,
        model_exchange: ModelExchange {
            model_identifier: interface.identifier,
            needs_execution_tool: false,
            // With event indicators, fmi2CompletedIntegratorStep tells the importer of a crossing it
            // has not located itself (an importer without root finding).
            completed_integrator_step_not_needed: interface.event_indicators == 0,
            once_per_process: false,
            no_memory_callbacks: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        co_simulation: CoSimulation {
            model_identifier: interface.identifier,
            needs_execution_tool: false,
            variable_step: true,
            interpolate_inputs: false,
            max_output_derivative_order: 0,
            asynchronous: false,
            once_per_process: false,
            no_memory_callbacks: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        unit_definitions: UnitDefinitions { units: unit_names.into_iter().map(unit_element).collect() },
        type_definitions: (!kinds.is_empty()).then(|| TypeDefinitions {
            types: kinds
                .iter()
                .map(|kind| SimpleType {
                    name: kind.name,
                    enumeration: EnumerationElement {
                        items: kind
                            .items
                            .iter()
                            .enumerate()
                            .map(|(i, (name, description))| Item { name, value: i + 1, description })
                            .collect(),
                    },
                })
                .collect(),
        }),
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: real_text(experiment.start_time),
            stop_time: real_text(experiment.stop_time),
            step_size: real_text(experiment.step_size),
        },
        model_variables: ModelVariables {
            variables: interface
                .variables
                .iter()
                .enumerate()
                .map(|(i, v)| ScalarVariable {
                    name: v.name,
                    value_reference: i,
                    description: v.description,
                    causality: causality_name(v.causality),
                    variability: variability_name(v.variability),
                    initial: initial_of(v),
                    kind: type_element(v),
                })
                .collect(),
        },
        model_structure: model_structure(interface),
    };
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    document.serialize(serializer).expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_deterministic_and_sensitive() {
        assert_eq!(guid_of("abc"), guid_of("abc"));
        assert_ne!(guid_of("abc"), guid_of("abd"));
        assert_eq!(guid_of("abc").as_str().len(), 38);
    }

    /// The inline text is the 32 hex digits of the hash, most significant first, grouped 8-4-4-4-12.
    #[test]
    fn guid_text_is_the_grouped_hex_of_the_hash() {
        let hash = "abc".bytes().fold(0x6c62272e07bb014262b821756295c58d_u128, |h, b| {
            (h ^ u128::from(b)).wrapping_mul(0x0000000001000000000000000000013B)
        });
        let hex = format!("{hash:032x}");
        let grouped =
            format!("{{{}-{}-{}-{}-{}}}", &hex[..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..]);
        assert_eq!(guid_of("abc").as_str(), grouped);
    }

    #[test]
    fn reals_round_trip() {
        for value in [0.1, 1e-3, 250.0, 1.0 / 3.0, 9.80665] {
            assert_eq!(real_text(value).parse::<f64>().unwrap(), value);
        }
    }
}
