//! `modelDescription.xml`, written from a model's [`ModelInfo`] with quick-xml: both
//! `<ModelExchange>` and `<CoSimulation>`, one modelIdentifier.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::logger::CATEGORIES;
use super::model::ModelInfo;
use super::variables::{DependencyKind, Initial, Start, Unknown, VarType, Variable};

pub(crate) fn num(v: f64) -> String {
    // Shortest text that reads back to the same f64.
    format!("{v}")
}

pub(crate) fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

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
            let head = [("modelIdentifier", info.model_identifier), ("needsExecutionTool", "false")];
            let tail = [
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", dd),
            ];
            let max_order = caps.max_output_derivative_order.to_string();
            let me = [("completedIntegratorStepNotNeeded", flag(caps.completed_integrator_step_not_needed))];
            let cs = [
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canInterpolateInputs", flag(caps.can_interpolate_inputs)),
                ("maxOutputDerivativeOrder", max_order.as_str()),
                ("canRunAsynchronuously", "false"),
            ];
            for (element, own) in [("ModelExchange", &me[..]), ("CoSimulation", &cs[..])] {
                w.create_element(element).with_attributes(head.iter().chain(own).chain(&tail).copied()).write_empty()?;
            }
            write_shared(w, info, false, |_| Ok(()))?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for v in &info.variables {
                    write_variable(w, v)?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                let by_index = |vr: u32| ("index", index(vr));
                w.create_element("Outputs").write_inner_content(|w| write_unknowns(w, "Unknown", &info.outputs, by_index))?;
                w.create_element("Derivatives").write_inner_content(|w| write_unknowns(w, "Unknown", &info.derivative_dependencies, by_index))?;
                w.create_element("InitialUnknowns").write_inner_content(|w| write_unknowns(w, "Unknown", &info.initial_unknowns, by_index))?;
                Ok(())
            })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

/// UnitDefinitions, LogCategories and DefaultExperiment, which both standards write alike;
/// `time_unit`: declare the unit "s" if the model has none (FMI 3.0's `time` has it);
/// `types`: what comes between the units and the log categories (FMI 3.0's TypeDefinitions).
pub(crate) fn write_shared(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    time_unit: bool,
    types: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
) -> io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in info.units {
            w.create_element("Unit").with_attribute(("name", u.name)).write_inner_content(|w| {
                let exps = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)];
                let attrs: Vec<(&str, String)> = exps.iter().filter(|(_, e)| *e != 0).map(|(n, e)| (*n, e.to_string())).collect();
                w.create_element("BaseUnit").with_attributes(attrs.iter().map(|(n, e)| (*n, e.as_str()))).write_empty()?;
                for (name, factor) in u.display {
                    w.create_element("DisplayUnit").with_attributes([("name", *name), ("factor", num(*factor).as_str())]).write_empty()?;
                }
                Ok(())
            })?;
        }
        if time_unit && !info.units.iter().any(|u| u.name == "s") {
            w.create_element("Unit").with_attribute(("name", "s")).write_inner_content(|w| w.create_element("BaseUnit").with_attribute(("s", "1")).write_empty().map(|_| ()))?;
        }
        Ok(())
    })?;
    types(w)?;
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in CATEGORIES {
            w.create_element("Category").with_attributes([("name", *name), ("description", *desc)]).write_empty()?;
        }
        Ok(())
    })?;
    let (start, stop, step) = info.default_experiment;
    w.create_element("DefaultExperiment")
        .with_attributes([("startTime", num(start).as_str()), ("stopTime", num(stop).as_str()), ("stepSize", num(step).as_str())])
        .write_empty()?;
    Ok(())
}

/// Unknowns of the model structure with their dependencies; `by` names a variable as each
/// standard does (FMI 2.0: `index`, 1-based; FMI 3.0: `valueReference`).
pub(crate) fn write_unknowns(w: &mut Writer<Vec<u8>>, element: &str, list: &[Unknown], by: impl Fn(u32) -> (&'static str, String)) -> io::Result<()> {
    for u in list {
        let (attr, me) = by(u.vr);
        let mut e = w.create_element(element).with_attribute((attr, me.as_str()));
        // No dependencies attribute: the unknown may depend on every known.
        let (idx, kinds);
        if let Some(deps) = &u.deps {
            idx = deps.iter().map(|(d, _)| by(*d).1).collect::<Vec<_>>().join(" ");
            kinds = deps
                .iter()
                .map(|(_, k)| match k {
                    DependencyKind::Constant => "constant",
                    DependencyKind::Dependent => "dependent",
                })
                .collect::<Vec<_>>()
                .join(" ");
            e = e.with_attribute(("dependencies", idx.as_str()));
            if !deps.is_empty() {
                e = e.with_attribute(("dependenciesKind", kinds.as_str()));
            }
        }
        e.write_empty()?;
    }
    Ok(())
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
    w.create_element("ScalarVariable").with_attributes(attrs).write_inner_content(|w| {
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
        r.push(("unit", v.unit));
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
