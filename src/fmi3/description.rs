//! FMI 3.0's `modelDescription.xml`, written from the same [`ModelInfo`] as FMI 2.0's: the
//! same variables with the same value references, names, units and meaning (Real → Float64,
//! Integer → Int32), `instantiationToken` = the GUID, and what FMI 3.0 adds: the independent
//! variable `time` and the event indicators as Float64 variables after the table's value
//! references, `<EventIndicator>` elements, dependencies by value reference.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi2::logger::CATEGORIES;
use crate::fmi2::model::ModelInfo;
use crate::fmi2::variables::{DependencyKind, Initial, Start, Unknown, VarType, Variable};

fn num(v: f64) -> String {
    // Shortest text that reads back to the same f64.
    format!("{v}")
}

fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

pub fn model_description_xml(info: &ModelInfo) -> String {
    write(info).expect("writing to a Vec cannot fail")
}

fn write(info: &ModelInfo) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let caps = &info.capabilities;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", info.model_identifier),
            ("instantiationToken", info.guid.as_str()),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", "TimberTruck cargo xtask"),
            ("variableNamingConvention", "flat"),
        ])
        .write_inner_content(|w| {
            let dd = flag(caps.provides_directional_derivative);
            let head = [("modelIdentifier", info.model_identifier), ("needsExecutionTool", "false")];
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
            let me = [("needsCompletedIntegratorStep", flag(!caps.completed_integrator_step_not_needed))];
            let cs = [
                ("canHandleVariableCommunicationStepSize", "true"),
                ("maxOutputDerivativeOrder", max_order.as_str()),
                ("providesIntermediateUpdate", "false"),
                ("mightReturnEarlyFromDoStep", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                // lift-off and landing are handled inside fmi3DoStep
                ("hasEventMode", "false"),
            ];
            for (element, own) in [("ModelExchange", &me[..]), ("CoSimulation", &cs[..])] {
                w.create_element(element).with_attributes(head.iter().chain(own).chain(&tail).copied()).write_empty()?;
            }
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
                // the unit of time, the independent variable
                if !info.units.iter().any(|u| u.name == "s") {
                    w.create_element("Unit").with_attribute(("name", "s")).write_inner_content(|w| w.create_element("BaseUnit").with_attribute(("s", "1")).write_empty().map(|_| ()))?;
                }
                Ok(())
            })?;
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
            w.create_element("ModelVariables").write_inner_content(|w| {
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
                        ("unit", "s"),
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
            w.create_element("ModelStructure").write_inner_content(|w| {
                unknowns(w, "Output", &info.outputs)?;
                unknowns(w, "ContinuousStateDerivative", &info.derivative_dependencies)?;
                unknowns(w, "InitialUnknown", &info.initial_unknowns)?;
                for k in 0..info.n_event_indicators {
                    w.create_element("EventIndicator").with_attribute(("valueReference", info.fmi3_event_indicator_vr(k).to_string().as_str())).write_empty()?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}

/// Unknowns with their dependencies, by value reference (FMI 2.0 used indices).
fn unknowns(w: &mut Writer<Vec<u8>>, element: &str, list: &[Unknown]) -> io::Result<()> {
    for u in list {
        let vr = u.vr.to_string();
        let mut e = w.create_element(element).with_attribute(("valueReference", vr.as_str()));
        // No dependencies attribute: the unknown may depend on every known.
        let (deps, kinds);
        if let Some(d) = &u.deps {
            deps = d.iter().map(|(v, _)| v.to_string()).collect::<Vec<_>>().join(" ");
            kinds = d
                .iter()
                .map(|(_, k)| match k {
                    DependencyKind::Constant => "constant",
                    DependencyKind::Dependent => "dependent",
                })
                .collect::<Vec<_>>()
                .join(" ");
            e = e.with_attribute(("dependencies", deps.as_str()));
            if !d.is_empty() {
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
    match v.ty {
        VarType::Real => {
            let start = v.start.as_ref().and_then(Start::number).map(num);
            let (min, max, nominal) = (v.min.map(num), v.max.map(num), v.nominal.map(num));
            let derivative = v.derivative_of.map(|s| s.to_string());
            attrs.push(("unit", v.unit));
            if let Some(d) = v.display_unit {
                attrs.push(("displayUnit", d));
            }
            for (name, value) in [("min", &min), ("max", &max), ("nominal", &nominal), ("start", &start), ("derivative", &derivative)] {
                if let Some(x) = value {
                    attrs.push((name, x.as_str()));
                }
            }
            w.create_element("Float64").with_attributes(attrs).write_empty()?;
        }
        VarType::Integer => {
            let start = match v.start {
                Some(Start::Integer(i)) => Some(i.to_string()),
                _ => None,
            };
            if let Some(s) = &start {
                attrs.push(("start", s.as_str()));
            }
            w.create_element("Int32").with_attributes(attrs).write_empty()?;
        }
        VarType::Boolean => {
            if let Some(Start::Boolean(b)) = v.start {
                attrs.push(("start", flag(b)));
            }
            w.create_element("Boolean").with_attributes(attrs).write_empty()?;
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
                    e.write_inner_content(|w| w.create_element("Start").with_attribute(("value", s)).write_empty().map(|_| ()))?;
                }
                None => {
                    e.write_empty()?;
                }
            }
        }
    }
    Ok(())
}
