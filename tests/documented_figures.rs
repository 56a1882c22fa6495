//! The figures that the README and the FMU's documentation page (`fmu-build/documentation/
//! index.html`, what an importer shows) state about what the FMU ships are the shipped files'
//! own: the metamodel's accuracy and filter constants (`fmu-build/resources/
//! default-metamodel.json`), the default system's dimensions (`fmu-build/resources/
//! default-system.toml`, the built-in system) and the parameters' defaults (the variable
//! table). A refit, a re-tune or a changed default fails here until the text says the new value.

use std::path::Path;

use towsim::TowedSystem;
use towsim::metamodel::Metamodel;
use towsim::system::BodySpec;
use towsim::units::FOOT;

fn text(relative: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn shipped_metamodel() -> Metamodel {
    Metamodel::from_json(
        &text("fmu-build/resources/default-metamodel.json"),
        "default-metamodel.json",
    )
    .expect("the shipped metamodel reads")
}

/// The error summary of the metamodel's model named `model` (as the file names it).
fn accuracy(metamodel: &Metamodel, model: &str) -> (f64, f64, f64) {
    let entry = metamodel
        .accuracy
        .iter()
        .find(|a| a.model == model)
        .unwrap_or_else(|| panic!("the metamodel reports no accuracy for {model:?}"));
    (
        entry.validation.max,
        entry.validation.rms,
        entry.fit_grid.max,
    )
}

fn assert_states(document: &str, file: &str, expected: &str) {
    let flat = document.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        flat.contains(expected),
        "{file} should say \"{expected}\" (the shipped files' value)"
    );
}

#[test]
fn readme_and_documentation_page_state_the_shipped_filter_constants() {
    let filter = shipped_metamodel().turn_filter;
    let (stage1, attack, release) = (filter.stage1, filter.attack, filter.release);
    assert_states(
        &text("README.md"),
        "README.md",
        &format!("({stage1:.3}, {attack:.3}, {release:.3};"),
    );
    assert_states(
        &text("fmu-build/documentation/index.html"),
        "index.html",
        &format!("{stage1:.3}, {attack:.3} and {release:.3} times scope over speed"),
    );
}

#[test]
fn readme_and_documentation_page_state_the_shipped_metamodel_s_accuracy() {
    let metamodel = shipped_metamodel();
    let (paper4, paper4_rms, paper4_on_grid) =
        accuracy(&metamodel, "heading_difference_deg (paper form, degree 4)");
    let (paper2, _, paper2_on_grid) =
        accuracy(&metamodel, "heading_difference_deg (paper form, degree 2)");
    let (table, table_rms, _) = accuracy(&metamodel, "heading_difference_deg (cubic table)");
    assert_states(
        &text("README.md"),
        "README.md",
        &format!(
            "DH is within {paper4:.2} deg (RMS {paper4_rms:.2}) in the paper's form and \
             {table:.2} deg (RMS {table_rms:.2}) from the table"
        ),
    );
    assert_states(
        &text("fmu-build/documentation/index.html"),
        "index.html",
        &format!(
            "DH {paper4:.2} deg (degree 4), {paper2:.2} deg (degree 2), {table:.2} deg (table); \
             on the fit grid's own points the paper form is off by up to {:.2} deg",
            paper4_on_grid.max(paper2_on_grid)
        ),
    );
}

#[test]
fn documentation_page_states_the_default_system_and_the_parameters_defaults() {
    let system = TowedSystem::default_system();
    let page = text("fmu-build/documentation/index.html");
    let feet = |metres: f64| format!("{}", (metres / FOOT * 10.0).round() / 10.0);
    let [tether, array, drogue] = [0, 1, 2].map(|i| feet(system.trailing[i].length()));
    let body_mass = match &system.body {
        BodySpec::Winged(body) => body.mass,
        BodySpec::Point(body) => body.mass,
    };
    assert_states(
        &page,
        "index.html",
        &format!(
            "{} ft faired cable, {:.0} lb body, {tether} ft tether, {array} ft array, {drogue} ft \
             drogue",
            feet(system.cable.length()),
            body_mass / 0.45359237
        ),
    );
    let offset = towsim::simulation::parameters::defaults::STATIC_OFFSET.to_degrees();
    assert_states(&page, "index.html", &format!("{offset:.2} deg by default"));
}

#[test]
fn documentation_page_and_interface_state_the_dynamic_mode_s_longest_step() {
    // The longest `fmi2DoStep` the time-domain model takes in one call, for the default
    // system at the start's default inputs (15 kn, 520 ft: the variable table's start values).
    let condition = towsim::Condition {
        ship_speed: 15.0 * towsim::units::KNOT,
        turn_rate: 0.0,
        cable_payed_out: 520.0 * FOOT,
    };
    let model = towsim::dynamic::DynamicModel::start(
        &TowedSystem::default_system(),
        towsim::dynamic::DynamicOptions::default(),
        &condition,
        0.0,
    )
    .unwrap();
    let limit = format!("some {:.0} s for the default system", model.max_advance());
    assert_states(
        &text("fmu-build/documentation/index.html"),
        "index.html",
        &limit,
    );
    assert_states(&text("docs/interface.md"), "docs/interface.md", &limit);
}
