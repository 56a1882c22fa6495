//! A model's `modelDescription.xml` of each standard and its guid or instantiation token,
//! written from the one description the model gives ([`Description3`]: the FMI 2.0 file has
//! no arrays and leaves them out) on first use and kept for the process (a `static` of the
//! model: instantiation checks the token, the tests compare each file with its committed copy).

use crate::Standard;
use crate::fmi2::model_description::guid_and_xml;
use crate::fmi3::model_description::{Description3, token_and_xml};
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
        let description = || (self.description)(standard);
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
