//! A model's `modelDescription.xml` of each standard and its guid or instantiation token,
//! written from the one description the model gives ([`Description3`]: the FMI 2.0 file has
//! no arrays and leaves them out) on first use and kept for the process (a `static` of the
//! model: instantiation checks the token, the tests compare each file with its committed copy).
//! A description is checked when it is generated ([`problems`]), so a model's test of its
//! committed copy also checks its declarations.

use crate::fmi2::model_description::guid_and_xml;
use crate::fmi3::model_description::{Description3, TIME_VALUE_REFERENCE, token_and_xml};
use crate::{LOG_CATEGORY_NAMES, Standard};
use std::collections::HashSet;
use std::path::Path;
use std::sync::OnceLock;

/// A model's two modelDescription.xml files, each generated when first asked for.
pub struct Generated<Id: 'static> {
    /// The description of the file of a standard (they may differ in their generation tool).
    description: fn(Standard) -> Description3<Id>,
    fmi2: OnceLock<(String, String)>,
    fmi3: OnceLock<(String, String)>,
}

impl<Id: Copy + PartialEq + 'static> Generated<Id> {
    pub const fn new(description: fn(Standard) -> Description3<Id>) -> Generated<Id> {
        Generated {
            description,
            fmi2: OnceLock::new(),
            fmi3: OnceLock::new(),
        }
    }

    /// The token and the file of `standard`.
    fn get(&self, standard: Standard) -> &(String, String) {
        let description = || {
            let description = (self.description)(standard);
            let problems = problems(&description);
            assert!(
                problems.is_empty(),
                "the declaration of {} is wrong: {}",
                description.base.model_identifier,
                problems.join("; ")
            );
            description
        };
        match standard {
            Standard::Fmi2 => self.fmi2.get_or_init(|| guid_and_xml(&description().base)),
            Standard::Fmi3 => self.fmi3.get_or_init(|| token_and_xml(&description())),
        }
    }

    /// The modelDescription.xml of `standard`.
    pub fn xml(&self, standard: Standard) -> &str {
        &self.get(standard).1
    }

    /// Its guid (FMI 2.0) or instantiation token (FMI 3.0), which instantiation checks.
    pub fn token(&self, standard: Standard) -> &str {
        &self.get(standard).0
    }
}

/// What is wrong with a model's declaration, one message each: a value reference or a name
/// used twice (the arrays' and FMI 3.0's `time` included), a unit that is not defined or a
/// variable with a unit but none of its display units, log categories other than the layer's.
pub fn problems<Id>(description: &Description3<Id>) -> Vec<String> {
    let d = &description.base;
    let mut found = Vec::new();
    let mut references = HashSet::from([TIME_VALUE_REFERENCE]);
    let mut names = HashSet::from(["time"]);
    let scalars = d.variables.iter().map(|v| (v.value_reference, v.name));
    let arrays = description.arrays.iter().flat_map(|a| {
        [
            (a.points_value_reference, a.points_name),
            (a.shape_value_reference, a.shape_name),
        ]
    });
    for (reference, name) in scalars.chain(arrays) {
        if !references.insert(reference) {
            found.push(format!(
                "value reference {reference} ({name}) is used twice"
            ));
        }
        if !names.insert(name) {
            found.push(format!("the name {name} is used twice"));
        }
    }
    let unit = |name: &str| d.units.iter().find(|u| u.name == name);
    for v in d.variables {
        let Some(unit_name) = v.unit else { continue };
        match (unit(unit_name), v.display_unit) {
            (None, _) => found.push(format!("{}: unit {unit_name} is not defined", v.name)),
            (Some(u), Some(display)) if u.display.iter().any(|x| x.name == display) => {}
            (Some(_), display) => found.push(format!(
                "{}: display unit {display:?} is not one of unit {unit_name}'s",
                v.name
            )),
        }
    }
    for a in description.arrays {
        if unit(a.unit).is_none() {
            found.push(format!("{}: unit {} is not defined", a.shape_name, a.unit));
        }
    }
    let categories: Vec<&str> = d.log_categories.iter().map(|(name, _)| *name).collect();
    if categories != LOG_CATEGORY_NAMES {
        found.push(format!(
            "the log categories are {categories:?} (allowed: the layer's {LOG_CATEGORY_NAMES:?})"
        ));
    }
    found
}

/// For a model's tests: fails when the committed copy at `relative` (to the crate directory
/// `crate_dir`) differs from `generated`, naming `regenerate`, the command that rewrites it;
/// with `TOWSIM_BLESS` set, writes it instead.
pub fn check_committed(crate_dir: &str, relative: &str, generated: &str, regenerate: &str) {
    let path = Path::new(crate_dir).join(relative);
    if std::env::var_os("TOWSIM_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().expect("a file has a parent")).expect("mkdir");
        std::fs::write(&path, generated).expect("write the committed copy");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} differs from what the declarations generate.\nRegenerate it with:\n    \
         TOWSIM_BLESS=1 {regenerate}\nand commit it.",
        path.display()
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_model::{PROFILE, TANK, description};
    use crate::variables::ArrayOutput;

    #[test]
    fn a_sound_declaration_has_no_problems() {
        assert_eq!(problems(&description(Standard::Fmi3)), Vec::<String>::new());
    }

    #[test]
    fn a_reference_or_name_used_twice_is_a_problem_naming_it() {
        let mut d = description(Standard::Fmi3);
        let clash: &'static [ArrayOutput<_>] = Box::leak(Box::new([ArrayOutput {
            points_value_reference: TANK[0].value_reference,
            shape_name: TANK[1].name,
            ..PROFILE[0]
        }]));
        d.arrays = clash;
        let found = problems(&d);
        assert_eq!(found.len(), 2, "{found:?}");
        assert!(found[0].contains("value reference 1 (profile.points) is used twice"));
        assert!(found[1].contains("the name label is used twice"));
    }

    #[test]
    fn an_undefined_unit_or_foreign_categories_are_problems() {
        let mut d = description(Standard::Fmi3);
        d.base.units = &[crate::units::METRES];
        d.base.log_categories = &[("logAll", "everything")];
        let found = problems(&d);
        assert!(
            found.iter().any(|p| p == "inflow: unit m/s is not defined"),
            "{found:?}"
        );
        assert!(
            found
                .iter()
                .any(|p| p.starts_with("the log categories are [\"logAll\"]"))
        );
    }
}
