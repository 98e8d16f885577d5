//! FMI 2.0's `modelDescription.xml`, written from a model's [`ModelInfo`] with quick-xml: both
//! `<ModelExchange>` and `<CoSimulation>`, one modelIdentifier.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi::model::ModelInfo;
use crate::fmi::variables::{Initial, Start, VarType, Variable};
use crate::fmi::xml::{flag, num, write_shared, write_unknowns};

/// The 1-based index of a variable in ModelVariables.
fn index(vr: u32) -> String {
    (vr + 1).to_string()
}

pub fn model_description_xml(info: &ModelInfo) -> String {
    write(info).expect("writing to a Vec cannot fail")
}

fn write(info: &ModelInfo) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let n_ind = info.n_event_indicators.to_string();
    let caps = &info.capabilities;
    let tool = info.generation_tool();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", info.model_identifier),
            ("guid", info.guid.as_str()),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", n_ind.as_str()),
        ])
        .write_inner_content(|w| {
            // The attributes both interface elements share, around each one's own.
            let dd = flag(caps.provides_directional_derivative);
            let head = [
                ("modelIdentifier", info.model_identifier),
                ("needsExecutionTool", "false"),
            ];
            let tail = [
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", dd),
            ];
            let max_order = caps.max_output_derivative_order.to_string();
            let me = [(
                "completedIntegratorStepNotNeeded",
                flag(caps.completed_integrator_step_not_needed),
            )];
            let cs = [
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canInterpolateInputs", flag(caps.can_interpolate_inputs)),
                ("maxOutputDerivativeOrder", max_order.as_str()),
                ("canRunAsynchronuously", "false"),
            ];
            for (element, own) in [("ModelExchange", &me[..]), ("CoSimulation", &cs[..])] {
                w.create_element(element)
                    .with_attributes(head.iter().chain(own).chain(&tail).copied())
                    .write_empty()?;
            }
            write_shared(w, info, false, |_| Ok(()))?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in &info.variables {
                        write_variable(w, v)?;
                    }
                    Ok(())
                })?;
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    let by_index = |vr: u32| ("index", index(vr));
                    w.create_element("Outputs").write_inner_content(|w| {
                        write_unknowns(w, "Unknown", &info.outputs, by_index)
                    })?;
                    w.create_element("Derivatives").write_inner_content(|w| {
                        write_unknowns(w, "Unknown", &info.derivative_dependencies, by_index)
                    })?;
                    w.create_element("InitialUnknowns")
                        .write_inner_content(|w| {
                            write_unknowns(w, "Unknown", &info.initial_unknowns, by_index)
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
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
    let start = v.start.as_ref().and_then(Start::number).map(num);
    let min = v.min.map(num);
    let max = v.max.map(num);
    let nominal = v.nominal.map(num);
    let derivative = v.derivative_of.map(index);
    w.create_element("ScalarVariable")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            match v.ty {
                VarType::Real => {}
                VarType::Integer => {
                    let start = match v.start {
                        Some(Start::Integer(i)) => Some(i.to_string()),
                        _ => None,
                    };
                    let mut e = w.create_element("Integer");
                    if let Some(s) = &start {
                        e = e.with_attribute(("start", s.as_str()));
                    }
                    e.write_empty()?;
                    return Ok(());
                }
                VarType::Boolean => {
                    let mut e = w.create_element("Boolean");
                    if let Some(Start::Boolean(b)) = v.start {
                        e = e.with_attribute(("start", flag(b)));
                    }
                    e.write_empty()?;
                    return Ok(());
                }
                VarType::String => {
                    let mut e = w.create_element("String");
                    if let Some(Start::String(s)) = v.start {
                        e = e.with_attribute(("start", s));
                    }
                    e.write_empty()?;
                    return Ok(());
                }
            }
            let mut r: Vec<(&str, &str)> = Vec::new();
            if let Some(d) = &derivative {
                r.push(("derivative", d.as_str()));
            }
            // (no unit: a quantity whose unit depends on the configuration)
            if !v.unit.is_empty() {
                r.push(("unit", v.unit));
            }
            if let Some(d) = v.display_unit {
                r.push(("displayUnit", d));
            }
            if let Some(m) = &min {
                r.push(("min", m.as_str()));
            }
            if let Some(m) = &max {
                r.push(("max", m.as_str()));
            }
            if let Some(n) = &nominal {
                r.push(("nominal", n.as_str()));
            }
            if let Some(s) = &start {
                r.push(("start", s.as_str()));
            }
            w.create_element("Real").with_attributes(r).write_empty()?;
            Ok(())
        })?;
    Ok(())
}
