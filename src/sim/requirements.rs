//! Actuator requirements: comparison with the report's table 2, storage sizing (section 4.1) and
//! a Ragone-chart selection of storage technologies (figure 13).
//!
//! # Table 2
//! The report's single-actuator figures: full sweep, peak power 130 kW and energy 493 kJ;
//! emergency surfacing, 10 kW and 80 kJ. We compare our peak `|P|` and drawn energy
//! `int max(P, 0) dt` with them as ratios (ours / report's).
//!
//! Two remarks explain most differences:
//! - Table 1 bounds the peak power: peak torque 1360 kN m times the rate limit 5 deg/s is
//!   119 kW, below table 2's 130 kW, so the report's full sweep must have exceeded a limit of
//!   table 1 (a rate of 6 deg/s, the tolerance of table 1, gives 142 kW).
//! - The hinge moment scales with the plane's lift. With the flagship planes (A_s = 3 m^2,
//!   Hoerner, eq. 30-31) the lift is `rho A_s C_s u^2 = 9192 u^2` N/rad; table 4's hull derivative
//!   `Z_ds = -1.58e5 u^2` implies 17.2 times more. Our default (Hoerner) run is therefore an order
//!   of magnitude below table 2, while the table-4 lift ([`super::maneuver::HingeLift`]) lands
//!   within a factor of about 2.5 of it (see `docs/simulation.md` for the numbers).
//!
//! # Storage sizing (section 4.1)
//! "The energy storage should be five times the encountered peak": `E_store = 5 max_m E_m`. With
//! the report's 493 kJ this is the 2465 kJ of section 4.1.
//!
//! # Ragone selection
//! A technology with specific energy `e` (Wh/kg), specific power `p` (W/kg) and energy density
//! `e_v` (Wh/L) needs the mass `m = max(E / e, P / p)` to store `E` and deliver `P`, and the volume
//! `V = m e / e_v`. It is *feasible* when `m` is within a mass budget (default 2000 kg per
//! actuator, about the 500 kg weight saving of Stafford and Osborne's retrofit four times over: a
//! documented judgement, not a report value). The table below holds representative mid-range
//! values of the usual Ragone charts (Christen and Carlen 2000; Winter and Brodd 2004;
//! Kularatna 2014); they are indicative, not vendor data:
//!
//! | technology                  | e (Wh/kg) | p (W/kg) | e_v (Wh/L) |
//! |-----------------------------|-----------|----------|------------|
//! | electrolytic capacitor      | 0.05      | 50000    | 0.1        |
//! | supercapacitor (EDLC)       | 5         | 5000     | 7          |
//! | hydraulic accumulator       | 1         | 2000     | 1          |
//! | flywheel                    | 20        | 2000     | 20         |
//! | lead-acid battery           | 35        | 200      | 80         |
//! | nickel-metal hydride        | 70        | 500      | 250        |
//! | lithium-ion (power cells)   | 100       | 2000     | 250        |
//! | lithium-ion (energy cells)  | 180       | 400      | 400        |
//!
//! # References
//! - Report section 4.1, tables 1-2, figure 13; ref. \[13\] for the factor five.
//! - T. Christen and M. W. Carlen, "Theory of Ragone plots", *J. Power Sources* 91 (2000).
//! - M. Winter and R. J. Brodd, "What are batteries, fuel cells, and supercapacitors?",
//!   *Chem. Rev.* 104 (2004).
//! - N. Kularatna, *Energy Storage Devices for Electronic Systems*, Academic Press, 2014.

use super::maneuver::ManeuverResult;
use serde::Serialize;

/// Table 2's full-sweep peak power, W.
pub const REPORT_FULL_SWEEP_PEAK_W: f64 = 130e3;
/// Table 2's full-sweep energy, J.
pub const REPORT_FULL_SWEEP_ENERGY_J: f64 = 493e3;
/// Table 2's emergency-surfacing peak power, W.
pub const REPORT_SURFACING_PEAK_W: f64 = 10e3;
/// Table 2's emergency-surfacing energy, J.
pub const REPORT_SURFACING_ENERGY_J: f64 = 80e3;
/// The storage factor of section 4.1.
pub const STORAGE_FACTOR: f64 = 5.0;
/// Table 1's peak torque, N m.
pub const TABLE1_PEAK_TORQUE_NM: f64 = 1.36e6;
/// Table 1's operating torque, N m.
pub const TABLE1_OPERATING_TORQUE_NM: f64 = 0.95e6;

/// One line of the comparison with table 2.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// What is compared, e.g. "full sweep peak power".
    pub quantity: String,
    /// The report's value (SI).
    pub report: f64,
    /// Ours (SI).
    pub ours: f64,
    /// `ours / report`.
    pub ratio: f64,
    /// The unit.
    pub unit: &'static str,
}

/// The table-2 lines for a maneuver result (empty for an unknown maneuver name).
pub fn compare_with_table2(result: &ManeuverResult) -> Vec<Comparison> {
    let (label, peak, energy) = match result.name {
        "full-sweep" => (
            "full sweep",
            REPORT_FULL_SWEEP_PEAK_W,
            REPORT_FULL_SWEEP_ENERGY_J,
        ),
        "emergency-surfacing" => (
            "emergency surfacing",
            REPORT_SURFACING_PEAK_W,
            REPORT_SURFACING_ENERGY_J,
        ),
        _ => return Vec::new(),
    };
    vec![
        Comparison {
            quantity: format!("{label} peak power"),
            report: peak,
            ours: result.peak_power_w,
            ratio: result.peak_power_w / peak,
            unit: "W",
        },
        Comparison {
            quantity: format!("{label} energy"),
            report: energy,
            ours: result.energy_j,
            ratio: result.energy_j / energy,
            unit: "J",
        },
    ]
}

/// The storage requirement `5 max E` of section 4.1, J.
pub fn storage_requirement(energies_j: &[f64]) -> f64 {
    STORAGE_FACTOR * energies_j.iter().copied().fold(0.0, f64::max)
}

/// A storage technology of the Ragone table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Technology {
    /// Its name.
    pub name: &'static str,
    /// Specific energy, Wh/kg.
    pub specific_energy_wh_kg: f64,
    /// Specific power, W/kg.
    pub specific_power_w_kg: f64,
    /// Energy density, Wh/L.
    pub energy_density_wh_l: f64,
}

/// The Ragone table of the module docs.
pub fn technologies() -> Vec<Technology> {
    let t = |name, e, p, ev| Technology {
        name,
        specific_energy_wh_kg: e,
        specific_power_w_kg: p,
        energy_density_wh_l: ev,
    };
    vec![
        t("electrolytic capacitor", 0.05, 50000.0, 0.1),
        t("supercapacitor (EDLC)", 5.0, 5000.0, 7.0),
        t("hydraulic accumulator", 1.0, 2000.0, 1.0),
        t("flywheel", 20.0, 2000.0, 20.0),
        t("lead-acid battery", 35.0, 200.0, 80.0),
        t("nickel-metal hydride", 70.0, 500.0, 250.0),
        t("lithium-ion (power cells)", 100.0, 2000.0, 250.0),
        t("lithium-ion (energy cells)", 180.0, 400.0, 400.0),
    ]
}

/// What limits a technology's size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Limit {
    /// The stored energy sets the mass.
    Energy,
    /// The delivered power sets the mass.
    Power,
}

/// A technology sized for a requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    /// The technology.
    pub technology: Technology,
    /// Mass `max(E/e, P/p)`, kg.
    pub mass_kg: f64,
    /// Volume, L.
    pub volume_l: f64,
    /// Whether energy or power sets the mass.
    pub limited_by: Limit,
    /// Whether the mass is within the budget.
    pub feasible: bool,
}

/// Sizes every technology for energy `energy_j` and power `power_w` under a mass budget (kg).
/// Sorted by mass, lightest first.
pub fn ragone_selection(energy_j: f64, power_w: f64, mass_budget_kg: f64) -> Vec<Sizing> {
    let energy_wh = energy_j / 3600.0;
    let mut out: Vec<Sizing> = technologies()
        .into_iter()
        .map(|t| {
            let m_e = energy_wh / t.specific_energy_wh_kg;
            let m_p = power_w / t.specific_power_w_kg;
            let (mass, limited_by) = if m_e >= m_p {
                (m_e, Limit::Energy)
            } else {
                (m_p, Limit::Power)
            };
            let volume = mass * t.specific_energy_wh_kg / t.energy_density_wh_l;
            Sizing {
                feasible: mass <= mass_budget_kg,
                technology: t,
                mass_kg: mass,
                volume_l: volume,
                limited_by,
            }
        })
        .collect();
    out.sort_by(|a, b| a.mass_kg.total_cmp(&b.mass_kg));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Section 4.1: five times the full-sweep energy of table 2 is 2465 kJ.
    #[test]
    fn storage_rule_reproduces_section_4_1() {
        let e = storage_requirement(&[REPORT_SURFACING_ENERGY_J, REPORT_FULL_SWEEP_ENERGY_J]);
        assert!((e - 2465e3).abs() < 1e-6);
    }

    #[test]
    fn table1_bounds_the_peak_power() {
        let bound = TABLE1_PEAK_TORQUE_NM * 5f64.to_radians();
        assert!(bound < REPORT_FULL_SWEEP_PEAK_W, "{bound}");
        assert!(TABLE1_PEAK_TORQUE_NM * 6f64.to_radians() > REPORT_FULL_SWEEP_PEAK_W);
    }

    #[test]
    fn ragone_sizing() {
        // 2465 kJ = 684.7 Wh at 130 kW.
        let s = ragone_selection(2465e3, 130e3, 2000.0);
        let li = s
            .iter()
            .find(|s| s.technology.name == "lithium-ion (power cells)")
            .unwrap();
        assert!((li.mass_kg - 65.0).abs() < 1e-9, "{}", li.mass_kg);
        assert_eq!(li.limited_by, Limit::Power);
        let edlc = s
            .iter()
            .find(|s| s.technology.name == "supercapacitor (EDLC)")
            .unwrap();
        assert!((edlc.mass_kg - 2465e3 / 3600.0 / 5.0).abs() < 1e-9);
        assert_eq!(edlc.limited_by, Limit::Energy);
        assert!(edlc.feasible);
        let cap = s
            .iter()
            .find(|s| s.technology.name == "electrolytic capacitor")
            .unwrap();
        assert!(!cap.feasible);
        assert!(s.windows(2).all(|w| w[0].mass_kg <= w[1].mass_kg));
    }
}
