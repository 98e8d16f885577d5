//! FMI 3.0's `modelDescription.xml`, written from the same [`ModelInfo`] as FMI 2.0's: the
//! same variables with the same value references, names, units and meaning (Real → Float64,
//! Integer → Int32), `instantiationToken` = the GUID, and what FMI 3.0 adds: the independent
//! variable `time` and the event indicators as Float64 variables after the table's value
//! references, `<EventIndicator>` elements, dependencies by value reference.
//!
//! A Float64's unit, display unit and nominal value come from a `Float64Type` of the
//! TypeDefinitions (`declaredType`), one per distinct combination: FMI 3.0 allows them on the
//! variable or on its type, and some importers (the `fmi` crate 0.8) read them on types only.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi::model::ModelInfo;
use crate::fmi::variables::{Initial, Start, VarType, Variable};
use crate::fmi::xml::{flag, num, write_shared, write_unknowns};

pub fn model_description_xml(info: &ModelInfo) -> String {
    write(info).expect("writing to a Vec cannot fail")
}

fn write(info: &ModelInfo) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let caps = &info.capabilities;
    let tool = info.generation_tool();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", info.model_identifier),
            ("instantiationToken", info.guid.as_str()),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "flat"),
        ])
        .write_inner_content(|w| {
            let dd = flag(caps.provides_directional_derivative);
            let head = [
                ("modelIdentifier", info.model_identifier),
                ("needsExecutionTool", "false"),
            ];
            let tail = [
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canGetAndSetFMUState", "true"),
                ("canSerializeFMUState", "true"),
                ("providesDirectionalDerivatives", dd),
                // J^T·seed by one directional derivative per known
                ("providesAdjointDerivatives", dd),
                ("providesPerElementDependencies", "false"),
                ("providesEvaluateDiscreteStates", "false"),
            ];
            let max_order = caps.max_output_derivative_order.to_string();
            let me = [(
                "needsCompletedIntegratorStep",
                flag(!caps.completed_integrator_step_not_needed),
            )];
            let cs = [
                ("canHandleVariableCommunicationStepSize", "true"),
                ("maxOutputDerivativeOrder", max_order.as_str()),
                ("providesIntermediateUpdate", "false"),
                ("mightReturnEarlyFromDoStep", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                // lift-off and landing are handled inside fmi3DoStep; with eventModeUsed a
                // step that met one reports eventHandlingNeeded
                ("hasEventMode", "true"),
            ];
            for (element, own) in [("ModelExchange", &me[..]), ("CoSimulation", &cs[..])] {
                w.create_element(element)
                    .with_attributes(head.iter().chain(own).chain(&tail).copied())
                    .write_empty()?;
            }
            let types = float_types(info);
            write_shared(w, info, true, |w| {
                w.create_element("TypeDefinitions")
                    .write_inner_content(|w| {
                        for t in &types {
                            let nominal = t.nominal.map(num);
                            let mut attrs = vec![("name", t.name.as_str()), ("unit", t.unit)];
                            if let Some(d) = t.display {
                                attrs.push(("displayUnit", d));
                            }
                            if let Some(n) = &nominal {
                                attrs.push(("nominal", n.as_str()));
                            }
                            w.create_element("Float64Type")
                                .with_attributes(attrs)
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                Ok(())
            })?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in &info.variables {
                        write_variable(w, v)?;
                    }
                    let time = info.fmi3_time_vr().to_string();
                    w.create_element("Float64")
                        .with_attributes([
                            ("name", "time"),
                            ("valueReference", time.as_str()),
                            ("description", "Simulation time"),
                            ("causality", "independent"),
                            ("variability", "continuous"),
                            ("declaredType", "s"),
                        ])
                        .write_empty()?;
                    for (k, (name, description)) in info.event_indicators.iter().enumerate() {
                        let vr = info.fmi3_event_indicator_vr(k).to_string();
                        w.create_element("Float64")
                            .with_attributes([
                                ("name", name.as_str()),
                                ("valueReference", vr.as_str()),
                                ("description", description.as_str()),
                                ("causality", "local"),
                                ("variability", "continuous"),
                            ])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    let by_vr = |vr: u32| ("valueReference", vr.to_string());
                    write_unknowns(w, "Output", &info.outputs, by_vr)?;
                    write_unknowns(
                        w,
                        "ContinuousStateDerivative",
                        &info.derivative_dependencies,
                        by_vr,
                    )?;
                    write_unknowns(w, "InitialUnknown", &info.initial_unknowns, by_vr)?;
                    for k in 0..info.n_event_indicators {
                        w.create_element("EventIndicator")
                            .with_attribute((
                                "valueReference",
                                info.fmi3_event_indicator_vr(k).to_string().as_str(),
                            ))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

/// A Float64Type: a unit with its display unit and nominal value.
#[derive(Clone, Debug, PartialEq)]
struct FloatType {
    name: String,
    unit: &'static str,
    display: Option<&'static str>,
    nominal: Option<f64>,
}

impl FloatType {
    fn of(v: &Variable) -> FloatType {
        let mut name = v.unit.to_string();
        if let Some(d) = v.display_unit {
            name.push_str(&format!(" in {d}"));
        }
        if let Some(n) = v.nominal {
            name.push_str(&format!(", nominal {}", num(n)));
        }
        FloatType {
            name,
            unit: v.unit,
            display: v.display_unit,
            nominal: v.nominal,
        }
    }
}

/// The distinct Float64Types of the Real variables, in order of first use, and "s" for time.
fn float_types(info: &ModelInfo) -> Vec<FloatType> {
    let mut out: Vec<FloatType> = Vec::new();
    let time = FloatType {
        name: "s".into(),
        unit: "s",
        display: None,
        nominal: None,
    };
    for t in info
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real && !v.unit.is_empty())
        .map(FloatType::of)
        .chain(std::iter::once(time))
    {
        if !out.iter().any(|o| o.name == t.name) {
            out.push(t);
        }
    }
    out
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut attrs = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
        ("causality", v.causality.xml()),
        ("variability", v.variability.xml()),
    ];
    match v.initial {
        Initial::None => {}
        Initial::Exact => attrs.push(("initial", "exact")),
        Initial::Calculated => attrs.push(("initial", "calculated")),
    }
    match v.ty {
        VarType::Real => {
            let start = v.start.as_ref().and_then(Start::number).map(num);
            let (min, max) = (v.min.map(num), v.max.map(num));
            let derivative = v.derivative_of.map(|s| s.to_string());
            // A variable without a unit (a quantity whose unit depends on the model's
            // configuration, e.g. a bridge's load effects) has no declared type.
            let declared = FloatType::of(v).name;
            if !v.unit.is_empty() {
                attrs.push(("declaredType", declared.as_str()));
            }
            for (name, value) in [
                ("min", &min),
                ("max", &max),
                ("start", &start),
                ("derivative", &derivative),
            ] {
                if let Some(x) = value {
                    attrs.push((name, x.as_str()));
                }
            }
            w.create_element("Float64")
                .with_attributes(attrs)
                .write_empty()?;
        }
        VarType::Integer => {
            let start = match v.start {
                Some(Start::Integer(i)) => Some(i.to_string()),
                _ => None,
            };
            if let Some(s) = &start {
                attrs.push(("start", s.as_str()));
            }
            w.create_element("Int32")
                .with_attributes(attrs)
                .write_empty()?;
        }
        VarType::Boolean => {
            if let Some(Start::Boolean(b)) = v.start {
                attrs.push(("start", flag(b)));
            }
            w.create_element("Boolean")
                .with_attributes(attrs)
                .write_empty()?;
        }
        VarType::String => {
            // FMI 3.0: a String's start value is an element (arrays have several)
            let start = match v.start {
                Some(Start::String(s)) => Some(s),
                _ => None,
            };
            let e = w.create_element("String").with_attributes(attrs);
            match start {
                Some(s) => {
                    e.write_inner_content(|w| {
                        w.create_element("Start")
                            .with_attribute(("value", s))
                            .write_empty()
                            .map(|_| ())
                    })?;
                }
                None => {
                    e.write_empty()?;
                }
            }
        }
    }
    Ok(())
}
