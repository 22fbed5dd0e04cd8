//! The F-16 data: aerodynamic and engine tables and the airframe constants, in the book's units.
//!
//! Source: Stevens & Lewis, *Aircraft Control and Simulation*, 2nd (2003) and 3rd (2015) ed.,
//! Appendix A (Fortran subroutines CX, CY, CZ, CM, CL, CN, DLDA, DLDR, DNDA, DNDR, DAMP, THRUST,
//! and the airframe parameters of F16), aerodynamic data from NASA TP-1538 (Nguyen et al. 1979).
//! The values are the printed ones (they reproduce the book's check case, Table 3.5-2, and its
//! trims, Tables 3.6-2/3.6-3); see `docs/data.md` for cells where transcriptions differ.
//!
//! Units here are the book's: ft, slug, lbf, s; table inputs in degrees (angles, deflections),
//! ft (altitude) or Mach; thrust in lbf. The physics is SI: [`si`] holds the exact conversion
//! factors, and each routine converts where a book quantity enters or leaves it.

use crate::math::table::{Axis, Table1, Table2};

/// Exact factors from the book's units to SI (multiply a book value by the factor).
pub mod si {
    /// m per ft (exact by definition).
    pub const FT: f64 = 0.3048;
    /// kg per slug (= lbf·s²/ft).
    pub const SLUG: f64 = 14.593902937206364;
    /// N per lbf (exact by definition).
    pub const LBF: f64 = 4.4482216152605;
    /// kg·m² per slug·ft².
    pub const SLUG_FT2: f64 = 1.3558179483314004;
}

// ---------------------------------------------------------------------------------------------
// Airframe constants (subroutine F16 and the book's text)
// ---------------------------------------------------------------------------------------------

/// Wing reference area, ft².
pub const S_FT2: f64 = 300.0;
/// Wing span, ft.
pub const B_FT: f64 = 30.0;
/// Mean aerodynamic chord, ft.
pub const CBAR_FT: f64 = 11.32;
/// Reference c.g. of the aerodynamic data, fraction of cbar.
pub const XCGR: f64 = 0.35;
/// Nominal c.g., fraction of cbar (the book also trims at 0.30 and 0.38; its check case is at
/// 0.40).
pub const XCG_NOMINAL: f64 = 0.35;
/// Mass, slug (weight 20,490 lbf at g = 32.17 ft/s²), as in the 2nd-edition code; the book
/// text's 25,000 lbf is inconsistent with its tables.
pub const MASS_SLUG: f64 = 636.94;
/// Roll moment of inertia, slug·ft².
pub const JX_SLUG_FT2: f64 = 9496.0;
/// Pitch moment of inertia, slug·ft².
pub const JY_SLUG_FT2: f64 = 55814.0;
/// Yaw moment of inertia, slug·ft².
pub const JZ_SLUG_FT2: f64 = 63100.0;
/// Product of inertia, slug·ft², in the book's sign convention: the tensor is
/// `[[Jx, 0, -Jxz], [0, Jy, 0], [-Jxz, 0, Jz]]`.
pub const JXZ_SLUG_FT2: f64 = 982.0;
/// The inertia constants c1..c9 rounded to four significant digits, as the book's first-edition
/// code has them (c3, c4, c7, c9 per slug·ft²). They, not the exact ones computed from the
/// inertias above, produced the published check case (Table 3.5-2).
pub const INERTIA_CONSTANTS_ROUNDED: [f64; 9] = [
    -0.770, 0.02755, 1.055e-4, 1.642e-6, 0.9604, 1.759e-2, 1.792e-5, -0.7336, 1.587e-5,
];
/// 1/mass of the same code, per slug (mass 636.9427 slug, not 636.94: the check case's vṫ
/// tells them apart).
pub const RM_PER_SLUG_ROUNDED: f64 = 1.57e-3;
/// Engine angular momentum along +x body, slug·ft²/s (constant, independent of power).
pub const HENG_SLUG_FT2_PER_S: f64 = 160.0;
/// Gravity, ft/s² (the book's value, not 32.174).
pub const G_FT_PER_S2: f64 = 32.17;
/// Degrees per radian as the book's code has it, for table arguments.
pub const RTOD: f64 = 57.29578;
/// Degrees per radian as CZ's beta term has it: `1 - (beta_deg / 57.3)^2`.
pub const CZ_BETA_SCALE_DEG: f64 = 57.3;
/// Aileron normalisation in the aero tables, deg: `dail = ail_deg / 20` (not the 21.5° limit).
pub const AILERON_NORM_DEG: f64 = 20.0;
/// Rudder normalisation in the aero tables, deg: `drdr = rdr_deg / 30`.
pub const RUDDER_NORM_DEG: f64 = 30.0;

// ---------------------------------------------------------------------------------------------
// Table axes
// ---------------------------------------------------------------------------------------------

/// Angle of attack, deg: -10, -5, ..., 45 (12 points). Every aerodynamic table uses it.
pub const ALPHA_DEG: Axis = Axis::uniform(-10.0, 5.0, 12);
/// Elevator, deg: -24, -12, 0, 12, 24.
pub const ELEVATOR_DEG: Axis = Axis::uniform(-24.0, 12.0, 5);
/// |beta|, deg: 0, 5, ..., 30 (CL and CN are odd in beta and tabulated on |beta|).
pub const ABS_BETA_DEG: Axis = Axis::uniform(0.0, 5.0, 7);
/// Signed beta, deg: -30, -20, ..., 30 (the control-derivative tables).
pub const BETA_DEG: Axis = Axis::uniform(-30.0, 10.0, 7);
/// Mach: 0, 0.2, ..., 1.0 (thrust tables, rows).
pub const MACH: Axis = Axis::uniform(0.0, 0.2, 6);
/// Altitude, ft: 0, 10,000, ..., 50,000 (thrust tables, columns).
pub const ALTITUDE_FT: Axis = Axis::uniform(0.0, 10000.0, 6);

// ---------------------------------------------------------------------------------------------
// Aerodynamic coefficient tables (basic, about xcgr; no damping)
// ---------------------------------------------------------------------------------------------

/// CX(elevator deg, alpha deg): body x-axis force coefficient.
pub const CX: Table2<5, 12> = Table2::new(
    ELEVATOR_DEG,
    ALPHA_DEG,
    [
        [
            -0.099, -0.081, -0.081, -0.063, -0.025, 0.044, 0.097, 0.113, 0.145, 0.167, 0.174, 0.166,
        ],
        [
            -0.048, -0.038, -0.04, -0.021, 0.016, 0.083, 0.127, 0.137, 0.162, 0.177, 0.179, 0.167,
        ],
        [
            -0.022, -0.02, -0.021, -0.004, 0.032, 0.094, 0.128, 0.13, 0.154, 0.161, 0.155, 0.138,
        ],
        [
            -0.04, -0.038, -0.039, -0.025, 0.006, 0.062, 0.087, 0.085, 0.1, 0.11, 0.104, 0.091,
        ],
        [
            -0.083, -0.073, -0.076, -0.072, -0.046, 0.012, 0.024, 0.025, 0.043, 0.053, 0.047, 0.04,
        ],
    ],
);

/// CZ(alpha deg) before the beta and elevator terms: body z-axis force coefficient.
pub const CZ_ALPHA: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        0.77, 0.241, -0.1, -0.416, -0.731, -1.053, -1.366, -1.646, -1.917, -2.12, -2.248, -2.229,
    ],
);

/// CM(elevator deg, alpha deg): pitching moment coefficient about xcgr.
pub const CM: Table2<5, 12> = Table2::new(
    ELEVATOR_DEG,
    ALPHA_DEG,
    [
        [
            0.205, 0.168, 0.186, 0.196, 0.213, 0.251, 0.245, 0.238, 0.252, 0.231, 0.198, 0.192,
        ],
        [
            0.081, 0.077, 0.107, 0.11, 0.11, 0.141, 0.127, 0.119, 0.133, 0.108, 0.081, 0.093,
        ],
        [
            -0.046, -0.02, -0.009, -0.005, -0.006, 0.01, 0.006, -0.001, 0.014, 0.0, -0.013, 0.032,
        ],
        [
            -0.174, -0.145, -0.121, -0.127, -0.129, -0.102, -0.097, -0.113, -0.087, -0.084, -0.069,
            -0.006,
        ],
        [
            -0.259, -0.202, -0.184, -0.193, -0.199, -0.15, -0.16, -0.167, -0.104, -0.076, -0.041,
            -0.005,
        ],
    ],
);

/// CL(|beta| deg, alpha deg): rolling moment coefficient; multiply by sign(beta).
pub const CL: Table2<7, 12> = Table2::new(
    ABS_BETA_DEG,
    ALPHA_DEG,
    [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            -0.001, -0.004, -0.008, -0.012, -0.016, -0.019, -0.02, -0.02, -0.015, -0.008, -0.013,
            -0.015,
        ],
        [
            -0.003, -0.009, -0.017, -0.024, -0.03, -0.034, -0.04, -0.037, -0.016, -0.002, -0.01,
            -0.019,
        ],
        [
            -0.001, -0.01, -0.02, -0.03, -0.039, -0.044, -0.05, -0.049, -0.023, -0.006, -0.014,
            -0.027,
        ],
        [
            0.0, -0.01, -0.022, -0.034, -0.047, -0.046, -0.059, -0.061, -0.033, -0.036, -0.035,
            -0.035,
        ],
        [
            0.007, -0.01, -0.023, -0.034, -0.049, -0.046, -0.068, -0.071, -0.06, -0.058, -0.062,
            -0.059,
        ],
        [
            0.009, -0.011, -0.023, -0.037, -0.05, -0.047, -0.074, -0.079, -0.091, -0.076, -0.077,
            -0.076,
        ],
    ],
);

/// CN(|beta| deg, alpha deg): yawing moment coefficient; multiply by sign(beta).
pub const CN: Table2<7, 12> = Table2::new(
    ABS_BETA_DEG,
    ALPHA_DEG,
    [
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            0.018, 0.019, 0.018, 0.019, 0.019, 0.018, 0.013, 0.007, 0.004, -0.014, -0.017, -0.033,
        ],
        [
            0.038, 0.042, 0.042, 0.042, 0.043, 0.039, 0.03, 0.017, 0.004, -0.035, -0.047, -0.057,
        ],
        [
            0.056, 0.057, 0.059, 0.058, 0.058, 0.053, 0.032, 0.012, 0.002, -0.046, -0.071, -0.073,
        ],
        [
            0.064, 0.077, 0.076, 0.074, 0.073, 0.057, 0.029, 0.007, 0.012, -0.034, -0.065, -0.041,
        ],
        [
            0.074, 0.086, 0.093, 0.089, 0.08, 0.062, 0.049, 0.022, 0.028, -0.012, -0.002, -0.013,
        ],
        [
            0.079, 0.09, 0.106, 0.106, 0.096, 0.08, 0.068, 0.03, 0.064, 0.015, 0.011, -0.001,
        ],
    ],
);

/// DLDA(beta deg, alpha deg): rolling moment per unit `ail_deg / 20`.
pub const DLDA: Table2<7, 12> = Table2::new(
    BETA_DEG,
    ALPHA_DEG,
    [
        [
            -0.041, -0.052, -0.053, -0.056, -0.05, -0.056, -0.082, -0.059, -0.042, -0.038, -0.027,
            -0.017,
        ],
        [
            -0.041, -0.053, -0.053, -0.053, -0.05, -0.051, -0.066, -0.043, -0.038, -0.027, -0.023,
            -0.016,
        ],
        [
            -0.042, -0.053, -0.052, -0.051, -0.049, -0.049, -0.043, -0.035, -0.026, -0.016, -0.018,
            -0.014,
        ],
        [
            -0.04, -0.052, -0.051, -0.052, -0.048, -0.048, -0.042, -0.037, -0.031, -0.026, -0.017,
            -0.012,
        ],
        [
            -0.043, -0.049, -0.048, -0.049, -0.043, -0.042, -0.042, -0.036, -0.025, -0.021, -0.016,
            -0.011,
        ],
        [
            -0.044, -0.048, -0.048, -0.047, -0.042, -0.041, -0.02, -0.028, -0.013, -0.014, -0.011,
            -0.01,
        ],
        [
            -0.043, -0.049, -0.047, -0.045, -0.042, -0.037, -0.003, -0.013, -0.01, -0.003, -0.007,
            -0.008,
        ],
    ],
);

/// DLDR(beta deg, alpha deg): rolling moment per unit `rdr_deg / 30`. (The book prints "-.000" at beta -30, alpha 30.)
pub const DLDR: Table2<7, 12> = Table2::new(
    BETA_DEG,
    ALPHA_DEG,
    [
        [
            0.005, 0.017, 0.014, 0.01, -0.005, 0.009, 0.019, 0.005, -0.0, -0.005, -0.011, 0.008,
        ],
        [
            0.007, 0.016, 0.014, 0.014, 0.013, 0.009, 0.012, 0.005, 0.0, 0.004, 0.009, 0.007,
        ],
        [
            0.013, 0.013, 0.011, 0.012, 0.011, 0.009, 0.008, 0.005, -0.002, 0.005, 0.003, 0.005,
        ],
        [
            0.018, 0.015, 0.015, 0.014, 0.014, 0.014, 0.014, 0.015, 0.013, 0.011, 0.006, 0.001,
        ],
        [
            0.015, 0.014, 0.013, 0.013, 0.012, 0.011, 0.011, 0.01, 0.008, 0.008, 0.007, 0.003,
        ],
        [
            0.021, 0.011, 0.01, 0.011, 0.01, 0.009, 0.008, 0.01, 0.006, 0.005, 0.0, 0.001,
        ],
        [
            0.023, 0.01, 0.011, 0.011, 0.011, 0.01, 0.008, 0.01, 0.006, 0.014, 0.02, 0.0,
        ],
    ],
);

/// DNDA(beta deg, alpha deg): yawing moment per unit `ail_deg / 20`.
pub const DNDA: Table2<7, 12> = Table2::new(
    BETA_DEG,
    ALPHA_DEG,
    [
        [
            0.001, -0.027, -0.017, -0.013, -0.012, -0.016, 0.001, 0.017, 0.011, 0.017, 0.008, 0.016,
        ],
        [
            0.002, -0.014, -0.016, -0.016, -0.014, -0.019, -0.021, 0.002, 0.012, 0.015, 0.015,
            0.011,
        ],
        [
            -0.006, -0.008, -0.006, -0.006, -0.005, -0.008, -0.005, 0.007, 0.004, 0.007, 0.006,
            0.006,
        ],
        [
            -0.011, -0.011, -0.01, -0.009, -0.008, -0.006, 0.0, 0.004, 0.007, 0.01, 0.004, 0.01,
        ],
        [
            -0.015, -0.015, -0.014, -0.012, -0.011, -0.008, -0.002, 0.002, 0.006, 0.012, 0.011,
            0.011,
        ],
        [
            -0.024, -0.01, -0.004, -0.002, -0.001, 0.003, 0.014, 0.006, -0.001, 0.004, 0.004, 0.006,
        ],
        [
            -0.022, 0.002, -0.003, -0.005, -0.003, -0.001, -0.009, -0.009, -0.001, 0.003, -0.002,
            0.001,
        ],
    ],
);

/// DNDR(beta deg, alpha deg): yawing moment per unit `rdr_deg / 30`.
pub const DNDR: Table2<7, 12> = Table2::new(
    BETA_DEG,
    ALPHA_DEG,
    [
        [
            -0.018, -0.052, -0.052, -0.052, -0.054, -0.049, -0.059, -0.051, -0.03, -0.037, -0.026,
            -0.013,
        ],
        [
            -0.028, -0.051, -0.043, -0.046, -0.045, -0.049, -0.057, -0.052, -0.03, -0.033, -0.03,
            -0.008,
        ],
        [
            -0.037, -0.041, -0.038, -0.04, -0.04, -0.038, -0.037, -0.03, -0.027, -0.024, -0.019,
            -0.013,
        ],
        [
            -0.048, -0.045, -0.045, -0.045, -0.044, -0.045, -0.047, -0.048, -0.049, -0.045, -0.033,
            -0.016,
        ],
        [
            -0.043, -0.044, -0.041, -0.041, -0.04, -0.038, -0.034, -0.035, -0.035, -0.029, -0.022,
            -0.009,
        ],
        [
            -0.052, -0.034, -0.036, -0.036, -0.035, -0.028, -0.024, -0.023, -0.02, -0.016, -0.01,
            -0.014,
        ],
        [
            -0.062, -0.034, -0.027, -0.028, -0.027, -0.027, -0.023, -0.023, -0.019, -0.009, -0.025,
            -0.01,
        ],
    ],
);

// ---------------------------------------------------------------------------------------------
// Damping derivatives vs alpha (subroutine DAMP, D(1)..D(9) in the order CXq, CYr, CYp, CZq,
// Clr, Clp, Cmq, Cnr, Cnp: r before p). Per unit nondimensional rate (cbar Q / 2vt, b P / 2vt,
// b R / 2vt).
// ---------------------------------------------------------------------------------------------

/// CXq: x-force due to pitch rate.
pub const CXQ: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -0.267, -0.11, 0.308, 1.34, 2.08, 2.91, 2.76, 2.05, 1.5, 1.49, 1.83, 1.21,
    ],
);

/// CYr: side force due to yaw rate.
pub const CYR: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        0.882, 0.852, 0.876, 0.958, 0.962, 0.974, 0.819, 0.483, 0.59, 1.21, -0.493, -1.04,
    ],
);

/// CYp: side force due to roll rate. The book prints -2.27 at alpha 45 (NASA TP-1538: -0.227); kept, it reproduces the published numbers.
pub const CYP: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -0.108, -0.108, -0.188, 0.11, 0.258, 0.226, 0.344, 0.362, 0.611, 0.529, 0.298, -2.27,
    ],
);

/// CZq: z-force due to pitch rate.
pub const CZQ: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -8.8, -25.8, -28.9, -31.4, -31.2, -30.7, -27.7, -28.2, -29.0, -29.8, -38.3, -35.3,
    ],
);

/// Clr: rolling moment due to yaw rate.
pub const CLR: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -0.126, -0.026, 0.063, 0.113, 0.208, 0.23, 0.319, 0.437, 0.68, 0.1, 0.447, -0.33,
    ],
);

/// Clp: roll damping.
pub const CLP: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -0.36, -0.359, -0.443, -0.42, -0.383, -0.375, -0.329, -0.294, -0.23, -0.21, -0.12, -0.1,
    ],
);

/// Cmq: pitch damping. The book prints -0.540 at alpha -5 (NASA TP-1538: -5.40); kept, it reproduces the published numbers.
pub const CMQ: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -7.21, -0.54, -5.23, -5.26, -6.11, -6.64, -5.69, -6.0, -6.2, -6.4, -6.6, -6.0,
    ],
);

/// Cnr: yaw damping.
pub const CNR: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        -0.38, -0.363, -0.378, -0.386, -0.37, -0.453, -0.55, -0.582, -0.595, -0.637, -1.02, -0.84,
    ],
);

/// Cnp: yawing moment due to roll rate.
pub const CNP: Table1<12> = Table1::new(
    ALPHA_DEG,
    [
        0.061, 0.052, 0.052, -0.012, -0.013, -0.024, 0.05, 0.15, 0.13, 0.158, 0.24, 0.15,
    ],
);

// ---------------------------------------------------------------------------------------------
// Engine thrust, lbf, vs (Mach, altitude ft) (subroutine THRUST). Rows are Mach, columns
// altitude: the Fortran DATA lists each Mach's six altitudes in turn.
// ---------------------------------------------------------------------------------------------

/// Idle thrust, lbf (Mach 0.6, 10,000 ft is -710 as printed; one transcription has -170).
pub const THRUST_IDLE: Table2<6, 6> = Table2::new(
    MACH,
    ALTITUDE_FT,
    [
        [1060.0, 670.0, 880.0, 1140.0, 1500.0, 1860.0],
        [635.0, 425.0, 690.0, 1010.0, 1330.0, 1700.0],
        [60.0, 25.0, 345.0, 755.0, 1130.0, 1525.0],
        [-1020.0, -710.0, -300.0, 350.0, 910.0, 1360.0],
        [-2700.0, -1900.0, -1300.0, -247.0, 600.0, 1100.0],
        [-3600.0, -1400.0, -595.0, -342.0, -200.0, 700.0],
    ],
);

/// Military (dry maximum) thrust, lbf.
pub const THRUST_MIL: Table2<6, 6> = Table2::new(
    MACH,
    ALTITUDE_FT,
    [
        [12680.0, 9150.0, 6200.0, 3950.0, 2450.0, 1400.0],
        [12680.0, 9150.0, 6313.0, 4040.0, 2470.0, 1400.0],
        [12610.0, 9312.0, 6610.0, 4290.0, 2600.0, 1560.0],
        [12640.0, 9839.0, 7090.0, 4660.0, 2840.0, 1660.0],
        [12390.0, 10176.0, 7750.0, 5320.0, 3250.0, 1930.0],
        [11680.0, 9848.0, 8050.0, 6100.0, 3800.0, 2310.0],
    ],
);

/// Maximum (afterburner) thrust, lbf.
pub const THRUST_MAX: Table2<6, 6> = Table2::new(
    MACH,
    ALTITUDE_FT,
    [
        [20000.0, 15000.0, 10800.0, 7000.0, 4000.0, 2500.0],
        [21420.0, 15700.0, 11225.0, 7323.0, 4435.0, 2600.0],
        [22700.0, 16860.0, 12250.0, 8154.0, 5000.0, 2835.0],
        [24240.0, 18910.0, 13760.0, 9285.0, 5700.0, 3215.0],
        [26070.0, 21075.0, 15975.0, 11115.0, 6860.0, 3950.0],
        [28886.0, 23319.0, 18300.0, 13484.0, 8642.0, 5057.0],
    ],
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_factors_are_consistent() {
        // slug = lbf·s²/ft and slug·ft² follow from ft and lbf
        assert!((si::SLUG - si::LBF / si::FT).abs() < 1e-12);
        assert!((si::SLUG_FT2 - si::SLUG * si::FT * si::FT).abs() < 1e-12);
    }

    #[test]
    fn spot_cells_read_as_printed() {
        // (row, column) at grid points, values checked by eye against the book's listing
        assert_eq!(CX.eval(0.0, 0.0), -0.021);
        assert_eq!(CX.eval(-24.0, 45.0), 0.166);
        assert_eq!(CZ_ALPHA.eval(5.0), -0.416);
        assert_eq!(CZ_ALPHA.eval(20.0), -1.366);
        assert_eq!(CM.eval(12.0, 10.0), -0.129);
        assert_eq!(CL.eval(5.0, 15.0), -0.019);
        assert_eq!(CN.eval(30.0, -10.0), 0.079);
        assert_eq!(DLDA.eval(-30.0, 20.0), -0.082);
        assert_eq!(DLDR.eval(-10.0, 30.0), -0.002);
        assert_eq!(DNDA.eval(-20.0, 35.0), 0.015);
        assert_eq!(DNDR.eval(30.0, -10.0), -0.062);
        assert_eq!(CYR.eval(45.0), -1.04);
    }

    #[test]
    fn damping_keeps_the_books_two_odd_cells() {
        assert_eq!(CYP.eval(45.0), -2.27);
        assert_eq!(CMQ.eval(-5.0), -0.540);
    }

    #[test]
    fn thrust_rows_are_mach_and_columns_altitude() {
        assert_eq!(THRUST_MIL.eval(0.0, 0.0), 12680.0);
        assert_eq!(THRUST_MIL.eval(0.0, 50000.0), 1400.0);
        assert_eq!(THRUST_MIL.eval(1.0, 0.0), 11680.0);
        assert_eq!(THRUST_IDLE.eval(0.6, 10000.0), -710.0);
        assert_eq!(THRUST_MAX.eval(1.0, 50000.0), 5057.0);
    }
}
