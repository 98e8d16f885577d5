//! What both standards' `modelDescription.xml` write alike: numbers, flags, units, log
//! categories, the default experiment and the model structure's unknowns (each standard's
//! `description.rs` writes the rest in its own schema).

use std::io;

use quick_xml::Writer;

use super::logger::CATEGORIES;
use super::model::ModelInfo;
use super::variables::{DependencyKind, Unknown};

pub fn num(v: f64) -> String {
    // Shortest text that reads back to the same f64.
    format!("{v}")
}

pub fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// UnitDefinitions, LogCategories and DefaultExperiment, which both standards write alike;
/// `time_unit`: declare the unit "s" if the model has none (FMI 3.0's `time` has it);
/// `types`: what comes between the units and the log categories (FMI 3.0's TypeDefinitions).
pub fn write_shared(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    time_unit: bool,
    types: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>,
) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in info.units {
                w.create_element("Unit")
                    .with_attribute(("name", u.name))
                    .write_inner_content(|w| {
                        let exps = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)];
                        let attrs: Vec<(&str, String)> = exps
                            .iter()
                            .filter(|(_, e)| *e != 0)
                            .map(|(n, e)| (*n, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(attrs.iter().map(|(n, e)| (*n, e.as_str())))
                            .write_empty()?;
                        for (name, factor) in u.display {
                            w.create_element("DisplayUnit")
                                .with_attributes([
                                    ("name", *name),
                                    ("factor", num(*factor).as_str()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            if time_unit && !info.units.iter().any(|u| u.name == "s") {
                w.create_element("Unit")
                    .with_attribute(("name", "s"))
                    .write_inner_content(|w| {
                        w.create_element("BaseUnit")
                            .with_attribute(("s", "1"))
                            .write_empty()
                            .map(|_| ())
                    })?;
            }
            Ok(())
        })?;
    types(w)?;
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in CATEGORIES {
            w.create_element("Category")
                .with_attributes([("name", *name), ("description", *desc)])
                .write_empty()?;
        }
        Ok(())
    })?;
    let (start, stop, step) = info.default_experiment;
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", num(start).as_str()),
            ("stopTime", num(stop).as_str()),
            ("stepSize", num(step).as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// Unknowns of the model structure with their dependencies; `by` names a variable as each
/// standard does (FMI 2.0: `index`, 1-based; FMI 3.0: `valueReference`).
pub fn write_unknowns(
    w: &mut Writer<Vec<u8>>,
    element: &str,
    list: &[Unknown],
    by: impl Fn(u32) -> (&'static str, String),
) -> io::Result<()> {
    for u in list {
        let (attr, me) = by(u.vr);
        let mut e = w
            .create_element(element)
            .with_attribute((attr, me.as_str()));
        // No dependencies attribute: the unknown may depend on every known.
        let (idx, kinds);
        if let Some(deps) = &u.deps {
            idx = deps
                .iter()
                .map(|(d, _)| by(*d).1)
                .collect::<Vec<_>>()
                .join(" ");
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
