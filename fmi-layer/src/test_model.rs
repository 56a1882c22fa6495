//! A small model for the layer's own tests: a tank whose level integrates its inflow, with a
//! parameter of every type, a check of its own, an array output and a state part.

// The generated id methods are not all used here.
#![allow(dead_code)]

use crate::fmi2::model_description::Description;
use crate::fmi3::model_description::Description3;
use crate::instance::Standard;
use crate::model::{Event, EventKind, Failure, Model, Outcome, with_start_values};
use crate::model_description::Generated;
use crate::snapshot::{Reader, Writer, finite};
use crate::state_format::Format;
use crate::units::{METRES, METRES_PER_SECOND};
use crate::variables::{
    ArrayOutput, Choice, Start, Value, ValueType, Variability, Variable as Row,
};
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq)]
pub struct Tank {
    pub gain: f64,
    pub label: String,
    pub scheme: i32,
    pub leaky: bool,
    /// Inflow [m/s].
    pub inflow: f64,
    /// Level [m].
    pub level: f64,
}

pub const SCHEME: Choice = Choice {
    summary: "integration scheme",
    items: &[(1, "euler", "explicit Euler"), (2, "exact", "exact")],
};

/// Most inflow the tank's own check takes [m/s].
pub const MOST_INFLOW: f64 = 100.0;

crate::declare_variables! {
    Tank, TankId, TANK;
    Gain: f64 = Row::parameter("gain", 1, ValueType::Real, Variability::Fixed, Start::Real(1.0),
        "gain").bounded(Some(0.0), Some(10.0))
        => get |m| m.gain, set |m, x| m.gain = x;
    Label: String = Row::parameter("label", 2, ValueType::String, Variability::Tunable,
        Start::String(""), "label")
        => get |m| m.label.clone(), set |m, x| m.label = x;
    Scheme: i32 = Row::parameter("scheme", 3, ValueType::Integer, Variability::Fixed,
        Start::Integer(1), "scheme").coded(&SCHEME)
        => get |m| m.scheme, set |m, x| m.scheme = x;
    Leaky: bool = Row::parameter("leaky", 4, ValueType::Boolean, Variability::Tunable,
        Start::Boolean(false), "leaky")
        => get |m| m.leaky, set |m, x| m.leaky = x;
    Inflow: f64 = Row::input("inflow", 100, "m/s", "kn", 0.0, "inflow")
        => get |m| m.inflow, set |m, x| m.inflow = x;
    Level: f64 = Row::output("level", 200, "m", "ft", &[], "level")
        => get |m| m.level;
}

pub const PROFILE: [ArrayOutput<TankId>; 1] = [ArrayOutput {
    points_name: "profile.points",
    points_value_reference: 300,
    points_start: 3,
    points_range: (2, 50),
    points_description: "points of profile",
    shape_name: "profile",
    shape_value_reference: 310,
    shape_description: "(index, level) at each point",
    unit: "m",
    columns: 2,
    initial_depends_on: &[],
}];

pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "warnings"),
    ("logStatusError", "errors"),
    ("logStatusFatal", "fatal errors"),
    ("logEvents", "events"),
    ("logSolver", "unused"),
    ("logAll", "everything"),
];

pub fn description(_standard: Standard) -> Description3<TankId> {
    Description3 {
        base: Description {
            model_identifier: "Tank",
            description: "a test tank",
            version: "0",
            license: "MIT",
            generation_tool: "fmi-layer tests".into(),
            units: &[METRES_PER_SECOND, METRES],
            log_categories: LOG_CATEGORIES,
            default_experiment: (0.0, 1.0, 0.5),
            variables: TANK,
        },
        arrays: &PROFILE,
    }
}

static GENERATED: Generated<TankId> = Generated::new(description);

impl Model for Tank {
    const STATE_FORMAT: Format = Format {
        magic: b"TANKTEST",
        version: 1,
        product: "tank",
    };
    const WITHOUT_RESOURCES: &'static str = "no resources";
    const ARRAYS: &'static [ArrayOutput<TankId>] = &PROFILE;

    fn model_descriptions() -> &'static Generated<TankId> {
        &GENERATED
    }

    fn instantiation_token(standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi2 => "{tank-2}",
            Standard::Fmi3 => "{tank-3}",
        }
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        with_start_values(Tank {
            gain: 0.0,
            label: String::new(),
            scheme: 0,
            leaky: false,
            inflow: 0.0,
            level: 0.0,
        })
    }

    fn check(&mut self, id: TankId, value: &Value) -> Outcome {
        match (id, value) {
            (TankId::Inflow, Value::Real(x)) if *x > MOST_INFLOW => {
                Err(format!("inflow = {x} m/s is more than the pump's {MOST_INFLOW} m/s").into())
            }
            (TankId::Label, _) => Ok(vec![Event {
                kind: EventKind::Progress,
                message: "label checked".into(),
            }]),
            _ => Ok(Vec::new()),
        }
    }

    fn initialize(&mut self, _start_time: f64) -> Outcome {
        self.level = 0.0;
        Ok(vec![Event {
            kind: EventKind::Progress,
            message: "tank started".into(),
        }])
    }

    fn step(&mut self, _time: f64, step: f64) -> Outcome {
        let level = self.level + self.gain * self.inflow * step;
        if level > 1e3 {
            return Err(Failure {
                events: vec![Event {
                    kind: EventKind::Warning,
                    message: "nearly full".into(),
                }],
                message: format!("the tank overflows: level {level} m"),
            });
        }
        self.level = level;
        Ok(Vec::new())
    }

    fn arrays(&mut self, points: &[usize]) -> Result<Vec<Vec<f64>>, String> {
        Ok(vec![
            (0..points[0])
                .flat_map(|i| [i as f64, self.level])
                .collect(),
        ])
    }

    fn write_state(&self, writer: &mut Writer) {
        writer.f64(self.level);
    }

    fn read_state(&mut self, reader: &mut Reader) -> Result<(), String> {
        self.level =
            finite("level", reader.f64().map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
        Ok(())
    }
}
