//! `modelDescription.xml`, written from the variable table with quick-xml.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::instance::MAX_OUTPUT_DERIVATIVE_ORDER;
use super::logger::CATEGORIES;
use super::variables::{self, Causality, Initial, Slot, VarType, Variability, Variable, UNITS};

pub const MODEL_IDENTIFIER: &str = "TimberTruck";

/// Default experiment: the report's runs last 8 s; 1 ms is the communication step of the
/// study (the model itself has no step-size limit).
pub const DEFAULT_STOP_TIME: f64 = 8.0;
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

fn num(v: f64) -> String {
    // Shortest text that reads back to the same f64.
    format!("{v}")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The 1-based index of a variable in ModelVariables.
fn index(v: &Variable) -> String {
    (v.vr + 1).to_string()
}

/// Inputs an output depends on directly (ModelStructure/Outputs).
fn output_dependencies(v: &Variable) -> Vec<&'static Variable> {
    let inputs = variables::table().iter().filter(|w| w.causality == Causality::Input);
    match v.slot {
        Slot::Force(i) | Slot::Road(i) => inputs.filter(|w| w.slot == Slot::Input(i)).collect(),
        Slot::ForceTotal => inputs.collect(),
        _ => Vec::new(),
    }
}

pub fn model_description_xml() -> String {
    write().expect("writing to a Vec cannot fail")
}

fn write() -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let description = "Dynamic tyre contact forces of a timber truck + drawbar + trailer (half vehicle, 20-state linear model of the TME180 2025 report) for bridge studies";
    let version = env!("CARGO_PKG_VERSION");
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", variables::guid()),
            ("description", description),
            ("version", version),
            ("generationTool", "TimberTruck cargo xtask"),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            let max_order = MAX_OUTPUT_DERIVATIVE_ORDER.to_string();
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "true"),
                    ("maxOutputDerivativeOrder", max_order.as_str()),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?;
            w.create_element("UnitDefinitions").write_inner_content(|w| {
                for u in UNITS {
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
                Ok(())
            })?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for (name, desc) in CATEGORIES {
                    w.create_element("Category").with_attributes([("name", *name), ("description", *desc)]).write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", "0"),
                    ("stopTime", num(DEFAULT_STOP_TIME).as_str()),
                    ("stepSize", num(DEFAULT_STEP_SIZE).as_str()),
                ])
                .write_empty()?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for v in variables::table() {
                    write_variable(w, v)?;
                }
                Ok(())
            })?;
            w.create_element("ModelStructure").write_inner_content(|w| {
                let table = variables::table();
                w.create_element("Outputs").write_inner_content(|w| {
                    for v in table.iter().filter(|v| v.causality == Causality::Output) {
                        let deps = output_dependencies(v);
                        let idx: Vec<String> = deps.iter().map(|d| index(d)).collect();
                        // road_i = road + z_i: a constant factor. F_i: Cw_i in contact, 0 in
                        // flight (lift-off), so a general dependency.
                        let kind = if matches!(v.slot, Slot::Road(_)) { "constant" } else { "dependent" };
                        let kinds: Vec<&str> = deps.iter().map(|_| kind).collect();
                        let (idx, kinds) = (idx.join(" "), kinds.join(" "));
                        let mut e = w.create_element("Unknown").with_attributes([("index", index(v).as_str()), ("dependencies", idx.as_str())]);
                        if !deps.is_empty() {
                            e = e.with_attribute(("dependenciesKind", kinds.as_str()));
                        }
                        e.write_empty()?;
                    }
                    Ok(())
                })?;
                w.create_element("InitialUnknowns").write_inner_content(|w| {
                    for v in table.iter().filter(|v| v.initial == Initial::Calculated) {
                        // No dependencies attribute: an initial unknown may depend on every
                        // parameter and input.
                        w.create_element("Unknown").with_attribute(("index", index(v).as_str())).write_empty()?;
                    }
                    Ok(())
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
        ("causality", causality(v.causality)),
        ("variability", variability(v.variability)),
    ];
    match v.initial {
        Initial::None => {}
        Initial::Exact => attrs.push(("initial", "exact")),
        Initial::Calculated => attrs.push(("initial", "calculated")),
    }
    let start = v.start.map(num);
    let min = v.min.map(num);
    let max = v.max.map(num);
    w.create_element("ScalarVariable").with_attributes(attrs).write_inner_content(|w| {
        match v.ty {
            VarType::Real => {}
            VarType::Integer => {
                let start = v.start.map(|s| (s as i64).to_string());
                let mut e = w.create_element("Integer");
                if let Some(s) = &start {
                    e = e.with_attribute(("start", s.as_str()));
                }
                e.write_empty()?;
                return Ok(());
            }
            VarType::Boolean => {
                let mut e = w.create_element("Boolean");
                if let Some(s) = v.start {
                    e = e.with_attribute(("start", if s != 0.0 { "true" } else { "false" }));
                }
                e.write_empty()?;
                return Ok(());
            }
            VarType::String => {
                let mut e = w.create_element("String");
                if v.start.is_some() {
                    e = e.with_attribute(("start", ""));
                }
                e.write_empty()?;
                return Ok(());
            }
        }
        let mut r: Vec<(&str, &str)> = vec![("unit", v.unit)];
        if let Some(d) = v.display_unit {
            r.push(("displayUnit", d));
        }
        if let Some(m) = &min {
            r.push(("min", m.as_str()));
        }
        if let Some(m) = &max {
            r.push(("max", m.as_str()));
        }
        if let Some(s) = &start {
            r.push(("start", s.as_str()));
        }
        w.create_element("Real").with_attributes(r).write_empty()?;
        Ok(())
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The checked-in file is what the code generates: value references, names and the GUID
    /// of the binary and of the XML cannot drift apart.
    #[test]
    fn checked_in_model_description_is_current() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");
        let on_disk = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            on_disk == model_description_xml(),
            "modelDescription/modelDescription.xml is out of date: run `cargo xtask fmu` (or `cargo xtask md`) and commit it"
        );
    }

    #[test]
    fn every_variable_appears_once_with_its_reference() {
        let xml = model_description_xml();
        for v in variables::table() {
            let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
            assert_eq!(xml.matches(&needle).count(), 1, "{needle}");
        }
        assert!(xml.contains(variables::guid()));
    }
}
