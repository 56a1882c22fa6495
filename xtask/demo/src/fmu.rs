//! The packaged FMU unpacked, as an importer does it: the archive extracted into a directory,
//! the GUID and value references read from its modelDescription.xml, the binary for this
//! platform loaded over the C ABI.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use quick_xml::XmlVersion;
use quick_xml::events::Event;

/// The FMU's binary for this machine, inside an unpacked FMI 2.0 FMU.
const LINUX64_BINARY: &str = "binaries/linux64/TowedSystem.so";

/// An FMU extracted into a directory.
pub struct UnpackedFmu {
    /// The GUID of its modelDescription.xml.
    pub guid: String,
    /// Its `resources/` folder as the `file://` URI fmi2Instantiate takes.
    pub resource_location: String,
    /// Its linux64 shared library.
    pub library: PathBuf,
    /// Value reference by variable name.
    references: HashMap<String, u32>,
}

impl UnpackedFmu {
    /// Extracts `fmu` into `dir` (emptied first) and reads its modelDescription.xml.
    pub fn unpack(fmu: &Path, dir: &Path) -> Result<UnpackedFmu> {
        let _ = std::fs::remove_dir_all(dir);
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let file =
            std::fs::File::open(fmu).with_context(|| format!("opening {}", fmu.display()))?;
        zip::ZipArchive::new(file)
            .and_then(|mut archive| archive.extract(dir))
            .with_context(|| format!("unpacking {}", fmu.display()))?;
        let description_path = dir.join("modelDescription.xml");
        let description = std::fs::read_to_string(&description_path)
            .with_context(|| format!("reading {}", description_path.display()))?;
        let (guid, references) = read_model_description(&description)
            .with_context(|| format!("reading {}", description_path.display()))?;
        let resources = std::fs::canonicalize(dir.join("resources"))
            .with_context(|| format!("{} has no resources folder", fmu.display()))?;
        Ok(UnpackedFmu {
            guid,
            resource_location: format!("file://{}", resources.display()),
            library: dir.join(LINUX64_BINARY),
            references,
        })
    }

    /// The value reference of the variable `name`.
    pub fn reference(&self, name: &str) -> Result<u32> {
        self.references
            .get(name)
            .copied()
            .with_context(|| format!("the FMU has no variable {name:?}"))
    }
}

/// The GUID and the value reference of every variable of a modelDescription.xml.
fn read_model_description(xml: &str) -> Result<(String, HashMap<String, u32>)> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut guid = None;
    let mut references = HashMap::new();
    loop {
        match reader.read_event()? {
            Event::Start(element) | Event::Empty(element) => {
                let attribute = |key: &str| -> Result<Option<String>> {
                    match element.try_get_attribute(key)? {
                        Some(value) => Ok(Some(
                            value
                                .normalized_value(XmlVersion::Implicit1_0)?
                                .into_owned(),
                        )),
                        None => Ok(None),
                    }
                };
                match element.name().as_ref() {
                    "fmiModelDescription" => guid = attribute("guid")?,
                    "ScalarVariable" => {
                        let (Some(name), Some(reference)) =
                            (attribute("name")?, attribute("valueReference")?)
                        else {
                            bail!("a ScalarVariable without name or valueReference");
                        };
                        let reference = reference
                            .parse()
                            .with_context(|| format!("valueReference of {name:?}"))?;
                        references.insert(name, reference);
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    let guid = guid.context("no guid on fmiModelDescription")?;
    Ok((guid, references))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_description_gives_the_guid_and_value_references() {
        let xml = r#"<?xml version="1.0"?>
            <fmiModelDescription fmiVersion="2.0" guid="{abc}">
              <ModelVariables>
                <ScalarVariable name="mode" valueReference="1"><Integer start="1"/></ScalarVariable>
                <ScalarVariable name="a &amp; b" valueReference="200"><Real/></ScalarVariable>
              </ModelVariables>
            </fmiModelDescription>"#;
        let (guid, references) = read_model_description(xml).unwrap();
        assert_eq!(guid, "{abc}");
        assert_eq!(references["mode"], 1);
        assert_eq!(references["a & b"], 200);
    }
}
