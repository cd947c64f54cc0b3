//! The FMI 3.0 model description as serde types (quick-xml): the subset this FMU uses,
//! in the element order of fmi3ModelDescription.xsd. Also read back for validation.
//! Units, display units, type items and log categories have the same shape as in FMI
//! 2.0 and reuse its types.

use serde::{Deserialize, Serialize};

pub use crate::xml::{Category, DefaultExperiment, Item, LogCategories, Unit, UnitDefinitions};

/// `<fmiModelDescription>` of FMI 3.0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description")]
    pub description: String,
    #[serde(rename = "@version")]
    pub version: String,
    #[serde(rename = "@license")]
    pub license: String,
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    pub variable_naming_convention: String,
    #[serde(rename = "ModelExchange")]
    pub model_exchange: ModelExchange,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: UnitDefinitions,
    #[serde(rename = "TypeDefinitions")]
    pub type_definitions: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<ModelExchange>` capability flags.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    pub needs_completed_integrator_step: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// `<CoSimulation>` capability flags.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
}

/// `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "Float64Type", default)]
    pub float64_types: Vec<Float64Type>,
    #[serde(rename = "EnumerationType")]
    pub enumeration_types: Vec<EnumerationType>,
}

/// `<Float64Type>`: the continuous states' nominal values travel in declared types (see
/// `fmi3::model_description`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Float64Type {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@nominal")]
    pub nominal: f64,
}

/// `<EnumerationType>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Item")]
    pub items: Vec<Item>,
}

/// `<ModelVariables>`: each variable is an element named by its type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value")]
    pub variables: Vec<Variable>,
}

/// One variable, by type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Variable {
    /// `<Float64>`.
    Float64(Float64),
    /// `<Int32>`.
    Int32(Int32),
    /// `<Enumeration>`.
    Enumeration(Enumeration),
}

impl Variable {
    /// The attributes every variable has.
    pub fn common(&self) -> Common<'_> {
        let (name, value_reference) = match self {
            Variable::Float64(v) => (&v.name, v.value_reference),
            Variable::Int32(v) => (&v.name, v.value_reference),
            Variable::Enumeration(v) => (&v.name, v.value_reference),
        };
        Common {
            name,
            value_reference,
        }
    }
}

/// The name and value reference of a variable of any type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Common<'a> {
    /// The variable's name.
    pub name: &'a str,
    /// Its value reference.
    pub value_reference: u32,
}

/// A variable element: the attributes every type has, then the type's own (serde's
/// `flatten` would pass quick-xml's attributes on as strings, so they are written out).
macro_rules! variable {
    ($(#[$doc:meta])* $name:ident { $($(#[$fdoc:meta])* $field:ident : $ty:ty,)* }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@valueReference")]
            pub value_reference: u32,
            #[serde(rename = "@description")]
            pub description: String,
            #[serde(rename = "@causality")]
            pub causality: String,
            #[serde(rename = "@variability")]
            pub variability: String,
            #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
            pub initial: Option<String>,
            $($(#[$fdoc])* pub $field: $ty,)*
        }
    };
}

variable!(
    /// `<Float64>`.
    Float64 {
        #[serde(rename = "@declaredType", default, skip_serializing_if = "Option::is_none")]
        declared_type: Option<String>,
        #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
        unit: Option<String>,
        #[serde(rename = "@displayUnit", default, skip_serializing_if = "Option::is_none")]
        display_unit: Option<String>,
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        min: Option<f64>,
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        max: Option<f64>,
        #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
        nominal: Option<f64>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        start: Option<f64>,
        /// The value reference of the state this variable is the derivative of.
        #[serde(rename = "@derivative", default, skip_serializing_if = "Option::is_none")]
        derivative: Option<u32>,
    }
);

variable!(
    /// `<Int32>`.
    Int32 {
        #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
        min: Option<i32>,
        #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
        max: Option<i32>,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        start: Option<i32>,
    }
);

variable!(
    /// `<Enumeration>` variable (accessed as Int64).
    Enumeration {
        #[serde(rename = "@declaredType")]
        declared_type: String,
        #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
        start: Option<i64>,
    }
);

/// `<ModelStructure>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Output")]
    pub outputs: Vec<Unknown>,
    #[serde(rename = "ContinuousStateDerivative", default)]
    pub derivatives: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    pub initial_unknowns: Vec<Unknown>,
}

/// `<Output>`, `<ContinuousStateDerivative>` or `<InitialUnknown>`: a value reference and the value references of the
/// knowns it depends on (absent: on all of them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<String>,
}

/// Indented XML with declaration.
pub fn to_string(md: &FmiModelDescription) -> String {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    md.serialize(ser).expect("the model description serialises");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// Parses a model description (validation of what was written).
pub fn parse(text: &str) -> Result<FmiModelDescription, String> {
    quick_xml::de::from_str(text).map_err(|e| e.to_string())
}
