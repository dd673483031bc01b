//! The API 617 separation-margin rules for a response peak.
//!
//! # Rules (API 617 7th/8th ed. and API 684 2nd ed.; AF = N_c/(N_2 − N_1))
//! - **AF < 2.5**, or no half-power points (the response does not fall to `peak/√2` on
//!   either side, or on one side within the speeds searched: a broad hump): the peak is
//!   *critically damped* and **no separation margin is required**.
//! - **AF ≥ 2.5**, peak **below** the minimum operating speed `N_min`:
//!   `SM_req = min(16, 17 (1 − 1/(AF − 1.5)))` % of `N_min`.
//! - **AF ≥ 2.5**, peak **above** the maximum continuous speed `N_mcs`:
//!   `SM_req = min(26, 10 + 17 (1 − 1/(AF − 1.5)))` % of `N_mcs`.
//! - A peak **inside** the range has a negative margin and fails whenever a margin is
//!   required (the nearer bound's rule gives the required value).
//! - An unbounded peak (an undamped resonance, AF = ∞) takes the limits 16 % and 26 %.
//!
//! Actual margins: below, `100 (N_min − N_c)/N_min`; above, `100 (N_c − N_mcs)/N_mcs`;
//! inside, `−min(100 (N_c − N_min)/N_min, 100 (N_mcs − N_c)/N_mcs)`.

use serde::{Deserialize, Serialize};

/// AF below this: critically damped, no separation margin required.
pub const CRITICALLY_DAMPED_AF: f64 = 2.5;

/// Which side of the operating range a peak lies on. JSON: `"below"`, `"inside"`, `"above"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RangeSide {
    /// Below the minimum operating speed.
    Below,
    /// Inside the operating range.
    Inside,
    /// Above the maximum continuous speed.
    Above,
}

/// Separation margin of a peak from the operating range (percent).
/// JSON fields: `side`, `actual_percent`, `required_percent` (0 when none is required),
/// `meets`, `required`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeparationMargin {
    /// Where the peak lies.
    pub side: RangeSide,
    /// Actual margin (%), negative inside the range.
    pub actual_percent: f64,
    /// Margin API 617 requires for this AF (%); 0 when none is required.
    pub required_percent: f64,
    /// `actual ≥ required` (always true when no margin is required), and false for a peak
    /// above the stability onset (see [`ResponsePeak`](super::ResponsePeak)).
    pub meets: bool,
    /// Whether API 617 requires a margin at all (false for a critically damped peak).
    pub required: bool,
}

/// API 617's required separation margin (%) for a peak on `side` with amplification factor
/// `af`: `None` when no margin is required (AF < 2.5, or `af = None`: no half-power points,
/// critically damped). An infinite AF (an undamped resonance) gives the limits 16 % and 26 %.
pub fn required_separation_margin(af: Option<f64>, side: RangeSide) -> Option<f64> {
    let af = af.filter(|a| !a.is_nan())?;
    if af < CRITICALLY_DAMPED_AF {
        return None;
    }
    let rule = 17.0 * (1.0 - 1.0 / (af - 1.5));
    Some(match side {
        RangeSide::Below => rule.min(16.0),
        RangeSide::Above | RangeSide::Inside => (10.0 + rule).min(26.0),
    })
}

/// The separation margin of a peak at `nc` from `[nmin, nmcs]` with amplification factor `af`
/// (`None`: no half-power points).
pub fn separation_margin(nc: f64, (nmin, nmcs): (f64, f64), af: Option<f64>) -> SeparationMargin {
    let (side, actual) = if nc < nmin {
        (RangeSide::Below, 100.0 * (nmin - nc) / nmin)
    } else if nc > nmcs {
        (RangeSide::Above, 100.0 * (nc - nmcs) / nmcs)
    } else {
        (
            RangeSide::Inside,
            -(100.0 * (nc - nmin) / nmin).min(100.0 * (nmcs - nc) / nmcs),
        )
    };
    let rule_side = match side {
        // Compare against the nearer bound's rule.
        RangeSide::Inside if (nc - nmin) / nmin <= (nmcs - nc) / nmcs => RangeSide::Below,
        RangeSide::Inside => RangeSide::Above,
        s => s,
    };
    let required = required_separation_margin(af, rule_side);
    SeparationMargin {
        side,
        actual_percent: actual,
        required_percent: required.unwrap_or(0.0),
        meets: required.is_none_or(|r| actual >= r),
        required: required.is_some(),
    }
}

/// Why a peak needs (or does not need) a margin, for a person.
pub(crate) fn margin_reason(af: Option<f64>, sm: &SeparationMargin) -> String {
    match af {
        None => "no half-power points: critically damped, no separation margin required (API 617)"
            .into(),
        Some(a) if a < CRITICALLY_DAMPED_AF => {
            format!("AF {a:.2} < 2.5: critically damped, no separation margin required (API 617)")
        }
        Some(a) if a.is_infinite() => format!(
            "unbounded response (undamped resonance): the limit {:.0} % applies (API 617)",
            sm.required_percent
        ),
        Some(a) => match sm.side {
            RangeSide::Below => format!(
                "AF {a:.2} ≥ 2.5, below the operating range: min(16, 17(1 − 1/(AF − 1.5))) = {:.1} % (API 617)",
                sm.required_percent
            ),
            _ => format!(
                "AF {a:.2} ≥ 2.5, {} the operating range: min(26, 10 + 17(1 − 1/(AF − 1.5))) = {:.1} % (API 617)",
                if sm.side == RangeSide::Inside {
                    "inside"
                } else {
                    "above"
                },
                sm.required_percent
            ),
        },
    }
}
