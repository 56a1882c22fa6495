//! The integer codes of the enumerations, in one place: the FMI variable table declares its
//! coded choices with these, the FMU states store them, and the tests read them from the
//! generated modelDescription.xml. A code is part of the released interface: never renumber
//! one.

use super::outputs::OutputStatus;
use super::parameters::{DriftAngleSource, Mode, OutsideEnvelope};
use super::winch::WinchMode;
use crate::metamodel::HeadingDifferenceModel;
use crate::turn_rate::TurnRateSource;

impl Mode {
    /// Every mode, in code order.
    pub const ALL: [Mode; 3] = [Mode::Fast, Mode::Accurate, Mode::Dynamic];

    /// The `mode` code.
    pub const fn code(self) -> i32 {
        match self {
            Mode::Fast => 1,
            Mode::Accurate => 2,
            Mode::Dynamic => 3,
        }
    }

    /// The mode with `code`, if any.
    pub fn from_code(code: i32) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| m.code() == code)
    }
}

impl WinchMode {
    /// Every winch mode, in code order.
    pub const ALL: [WinchMode; 4] = [
        WinchMode::Length,
        WinchMode::Rate,
        WinchMode::Tension,
        WinchMode::Depth,
    ];

    /// The `winch.mode` code.
    pub const fn code(self) -> i32 {
        match self {
            WinchMode::Length => 1,
            WinchMode::Rate => 2,
            WinchMode::Tension => 3,
            WinchMode::Depth => 4,
        }
    }

    /// The winch mode with `code`, if any.
    pub fn from_code(code: i32) -> Option<WinchMode> {
        WinchMode::ALL.into_iter().find(|m| m.code() == code)
    }
}

impl TurnRateSource {
    /// Every source, in code order.
    pub const ALL: [TurnRateSource; 2] = [TurnRateSource::Heading, TurnRateSource::YawRate];

    /// The `turnRateSource` code.
    pub const fn code(self) -> i32 {
        match self {
            TurnRateSource::Heading => 1,
            TurnRateSource::YawRate => 2,
        }
    }

    /// The source with `code`, if any.
    pub fn from_code(code: i32) -> Option<TurnRateSource> {
        TurnRateSource::ALL.into_iter().find(|s| s.code() == code)
    }
}

impl HeadingDifferenceModel {
    /// Every model, in code order.
    pub const ALL: [HeadingDifferenceModel; 3] = [
        HeadingDifferenceModel::PaperDegree2,
        HeadingDifferenceModel::PaperDegree4,
        HeadingDifferenceModel::Table,
    ];

    /// The `fastHeadingDifference` code.
    pub const fn code(self) -> i32 {
        match self {
            HeadingDifferenceModel::PaperDegree2 => 1,
            HeadingDifferenceModel::PaperDegree4 => 2,
            HeadingDifferenceModel::Table => 3,
        }
    }

    /// The model with `code`, if any.
    pub fn from_code(code: i32) -> Option<HeadingDifferenceModel> {
        HeadingDifferenceModel::ALL
            .into_iter()
            .find(|m| m.code() == code)
    }
}

impl DriftAngleSource {
    /// Every source, in code order.
    pub const ALL: [DriftAngleSource; 2] =
        [DriftAngleSource::Formula, DriftAngleSource::SwayVelocity];

    /// The `driftAngleSource` code.
    pub const fn code(self) -> i32 {
        match self {
            DriftAngleSource::Formula => 1,
            DriftAngleSource::SwayVelocity => 2,
        }
    }

    /// The source with `code`, if any.
    pub fn from_code(code: i32) -> Option<DriftAngleSource> {
        DriftAngleSource::ALL.into_iter().find(|s| s.code() == code)
    }
}

impl OutsideEnvelope {
    /// Every choice, in code order.
    pub const ALL: [OutsideEnvelope; 3] = [
        OutsideEnvelope::Accurate,
        OutsideEnvelope::Clamp,
        OutsideEnvelope::Error,
    ];

    /// The `fastOutsideEnvelope` code.
    pub const fn code(self) -> i32 {
        match self {
            OutsideEnvelope::Accurate => 1,
            OutsideEnvelope::Clamp => 2,
            OutsideEnvelope::Error => 3,
        }
    }

    /// The choice with `code`, if any.
    pub fn from_code(code: i32) -> Option<OutsideEnvelope> {
        OutsideEnvelope::ALL.into_iter().find(|c| c.code() == code)
    }
}

impl OutputStatus {
    /// Every status, in code order.
    pub const ALL: [OutputStatus; 3] = [
        OutputStatus::Ok,
        OutputStatus::InputOutOfRange,
        OutputStatus::NotConverged,
    ];

    /// The `status` code.
    pub const fn code(self) -> i32 {
        match self {
            OutputStatus::Ok => 0,
            OutputStatus::InputOutOfRange => 1,
            OutputStatus::NotConverged => 2,
        }
    }

    /// The status with `code`, if any.
    pub fn from_code(code: i32) -> Option<OutputStatus> {
        OutputStatus::ALL.into_iter().find(|s| s.code() == code)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_converts_back_to_its_enumeration_and_others_are_refused() {
        for mode in Mode::ALL {
            assert_eq!(Mode::from_code(mode.code()), Some(mode));
        }
        for source in TurnRateSource::ALL {
            assert_eq!(TurnRateSource::from_code(source.code()), Some(source));
        }
        for model in HeadingDifferenceModel::ALL {
            assert_eq!(HeadingDifferenceModel::from_code(model.code()), Some(model));
        }
        for source in DriftAngleSource::ALL {
            assert_eq!(DriftAngleSource::from_code(source.code()), Some(source));
        }
        for choice in OutsideEnvelope::ALL {
            assert_eq!(OutsideEnvelope::from_code(choice.code()), Some(choice));
        }
        for status in OutputStatus::ALL {
            assert_eq!(OutputStatus::from_code(status.code()), Some(status));
        }
        assert_eq!(Mode::from_code(0), None);
        assert_eq!(Mode::from_code(4), None);
        assert_eq!(TurnRateSource::from_code(0), None);
        assert_eq!(HeadingDifferenceModel::from_code(4), None);
        assert_eq!(DriftAngleSource::from_code(3), None);
        assert_eq!(OutsideEnvelope::from_code(0), None);
        assert_eq!(OutsideEnvelope::from_code(4), None);
        assert_eq!(OutputStatus::from_code(3), None);
    }
}
