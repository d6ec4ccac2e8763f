//! Tests of the trajectories: plans against their limits, derivatives against finite
//! differences, validation messages, serde round trips.

use super::*;
use proptest::prelude::*;

/// A point-to-point config from -0.2 m: a trapezoid when `j` is `None`, else an S-curve.
fn ptp(d: f64, v: f64, a: f64, j: Option<f64>, w: f64, n: u32) -> TrajectoryConfig {
    let (start_m, distance_m, vmax_mps, amax_mps2, dwell_s, cycles) = (-0.2, d, v, a, w, n);
    match j {
        None => TrajectoryConfig::Trapezoid { start_m, distance_m, vmax_mps, amax_mps2, dwell_s, cycles },
        Some(jmax_mps3) => {
            TrajectoryConfig::SCurve { start_m, distance_m, vmax_mps, amax_mps2, jmax_mps3, dwell_s, cycles }
        }
    }
}

#[test]
fn sweep_starts_and_ends_at_rest_with_consistent_derivatives() {
    let c = TrajectoryConfig::Sweep {
        start_m: -0.04,
        amplitude_m: 0.04,
        f_start_hz: 0.2,
        f_end_hz: 3.0,
        sweep_s: 10.0,
        dwell_s: 0.5,
    };
    let tr = c.build().unwrap();
    let end = tr.duration_s() - 0.5;
    for t in [0.0, 0.3, end + 1e-9, tr.duration_s()] {
        let s = tr.sample(t);
        assert!(s.yd_m == -0.04 && s.vd_mps == 0.0, "rest at {t}: {s:?}");
    }
    let just_before = tr.sample(end - 1e-7);
    assert!(just_before.vd_mps.abs() < 1e-4 && (just_before.yd_m + 0.04).abs() < 1e-9, "{just_before:?}");
    let h = 1e-6;
    for k in 1..200 {
        let t = 0.5 + k as f64 * 0.05;
        let (a, b) = (tr.sample(t - h), tr.sample(t + h));
        let s = tr.sample(t);
        assert!(close((b.yd_m - a.yd_m) / (2.0 * h), s.vd_mps, 1e-6), "v at {t}");
        assert!(close((b.vd_mps - a.vd_mps) / (2.0 * h), s.ad_mps2, 1e-4), "a at {t}");
        assert!(s.yd_m >= -0.04 - 1e-12 && s.yd_m <= 0.04 + 1e-12);
    }
    assert_eq!(c.span_m(), (-0.04, 0.04));
}

fn sine(center_m: f64, amplitude_m: f64, freq_hz: f64, cycles: u32) -> TrajectoryConfig {
    TrajectoryConfig::Sine { center_m, amplitude_m, freq_hz, cycles }
}

fn close(x: f64, y: f64, tol: f64) -> bool {
    (x - y).abs() <= tol
}

/// Checks limits, continuity, phase labels, targets and derivatives.
fn check(c: &TrajectoryConfig) -> (Trajectory, Ptp) {
    let tr = c.build().unwrap();
    let Params::Ptp(start, _, vmax, amax, jmax, dwell, cycles) = c.params() else {
        panic!("not point-to-point")
    };
    let Kind::PointToPoint(p) = tr.kind else { panic!("not point-to-point") };
    let (n, scale, jmax) = (20_000, start.abs().max(p.end.abs()), jmax.unwrap_or(f64::INFINITY));
    let dt = tr.duration_s() * 1.02 / n as f64;
    let lip = |rate: f64, floor: f64| rate * dt * (1.0 + 1e-9) + floor;
    let mut prev = tr.sample(0.0);
    for i in 1..=n {
        let s = tr.sample(i as f64 * dt);
        assert!(s.vd_mps.abs() <= vmax * (1.0 + 1e-12), "{s:?}");
        assert!(s.ad_mps2.abs() <= amax * (1.0 + 1e-12), "{s:?}");
        assert!(close(s.yd_m, prev.yd_m, lip(vmax, 1e-15 * scale)));
        assert!(close(s.vd_mps, prev.vd_mps, lip(amax, 1e-12 * vmax)));
        assert!(close(s.ad_mps2, prev.ad_mps2, lip(jmax, 1e-12 * amax)));
        match s.phase {
            Phase::Cruise => assert_eq!(s.vd_mps.abs(), vmax),
            Phase::Dwell => assert!(s.vd_mps == 0.0 && s.ad_mps2 == 0.0),
            Phase::Accel => assert!(s.vd_mps * s.ad_mps2 >= 0.0, "{s:?}"),
            Phase::Decel => assert!(s.vd_mps * s.ad_mps2 <= 0.0, "{s:?}"),
            Phase::Moving => panic!("moving in a point-to-point profile"),
        }
        prev = s;
    }
    // Each move lands at its target (approached from inside the move).
    let (tol, eps) = (1e-12 * scale.max((p.end - start).abs()), p.t_move * 1e-13);
    for t0 in (0..cycles).map(|k| f64::from(k) * p.period) {
        let (out, back) = (t0 + p.t_move - eps, t0 + 2.0 * p.t_move + dwell - eps);
        assert!(close(tr.sample(out).yd_m, p.end, tol));
        assert!(close(tr.sample(back).yd_m, start, tol));
        assert_eq!(tr.sample(t0 + p.t_move).yd_m, p.end);
    }
    assert_eq!(tr.sample(tr.duration_s()), rest(start));
    assert_eq!(tr.sample(-1.0), tr.sample(0.0));
    // Central differences, skipping phase changes (where yd'' may jump).
    let (h, e) = (p.t_move * 1e-6, 4.0 * f64::EPSILON);
    let v_tol = 1e-6 * vmax + p.jerk * h * h + e * scale / h;
    let a_tol = 1e-6 * amax + p.jerk * h + e * vmax / h;
    for i in 0..3000 {
        let t = tr.duration_s() * (i as f64 + 0.37) / 3000.0;
        let (m, s0, s1) = (tr.sample(t), tr.sample(t - h), tr.sample(t + h));
        let v_num = (s1.yd_m - s0.yd_m) / (2.0 * h);
        let a_num = (s1.vd_mps - s0.vd_mps) / (2.0 * h);
        let same = s0.phase == s1.phase;
        assert!(!same || close(v_num, m.vd_mps, v_tol), "t {t}: {v_num} vs {m:?}");
        assert!(!same || close(a_num, m.ad_mps2, a_tol), "t {t}: {a_num} vs {m:?}");
    }
    (tr, p)
}

fn has_cruise(tr: &Trajectory) -> bool {
    (0..10_000).any(|i| tr.sample(tr.duration_s() * i as f64 / 1e4).phase == Phase::Cruise)
}

#[test]
fn paper_trapezoid_duration_and_phases() {
    let (tr, _) = check(&TrajectoryConfig::default());
    let t_move = 0.4 / 2.0 + 2.0 / 45.0; // d / v + v / a
    assert!(close(tr.duration_s(), 2.0 * (2.0 * t_move + 0.6), 1e-12));
    let s = tr.sample(0.05);
    assert!(close(s.yd_m, -0.1 - 2.0 / 45.0, 1e-15));
    assert!(s.vd_mps == 2.0 && s.phase == Phase::Cruise);
    let back = tr.sample(t_move + 0.3 + 0.01);
    assert!(back.vd_mps < 0.0 && back.ad_mps2 < 0.0 && back.phase == Phase::Accel);
    assert_eq!(tr.sample(t_move + 0.1).phase, Phase::Dwell);
    assert_eq!(tr.sample(f64::NAN), tr.sample(0.0));
    assert_eq!(tr.config(), &TrajectoryConfig::default());
}

#[test]
fn low_speed_moves_are_accurate() {
    let (tr, _) = check(&ptp(0.001, 0.0002, 0.005, None, 0.5, 2));
    assert!(has_cruise(&tr));
    assert!(close(tr.duration_s(), 2.0 * (2.0 * (5.0 + 0.04) + 1.0), 1e-12));
    check(&ptp(-0.001, 0.0002, 0.005, Some(0.1), 0.5, 1));
}

#[test]
fn triangular_when_distance_short() {
    let (tr, p) = check(&ptp(0.05, 2.0, 45.0, None, 0.0, 1)); // 0.05 < v^2 / a
    assert!(!has_cruise(&tr) && p.t_v == 0.0);
    assert!(close(p.v_peak, (0.05f64 * 45.0).sqrt(), 1e-15));
    assert!(close(tr.duration_s(), 4.0 * p.v_peak / 45.0, 1e-12));
}

#[test]
fn negative_distance_mirrors() {
    let pos = check(&ptp(0.3, 1.0, 20.0, Some(900.0), 0.2, 2)).0;
    let neg = check(&ptp(-0.3, 1.0, 20.0, Some(900.0), 0.2, 2)).0;
    assert_eq!(pos.duration_s(), neg.duration_s());
    for t in (0..1000).map(|i| i as f64 * 2e-3) {
        let (p, n) = (pos.sample(t), neg.sample(t));
        assert!(close(p.yd_m + 0.2, -(n.yd_m + 0.2), 1e-15) && p.phase == n.phase);
        assert!(p.vd_mps == -n.vd_mps && p.ad_mps2 == -n.ad_mps2);
    }
}

#[test]
fn scurve_plans() {
    let (tr, p) = check(&ptp(0.4, 2.0, 45.0, Some(2000.0), 0.1, 2));
    let t_move = 0.2 + 2.0 / 45.0 + 45.0 / 2000.0; // d / v + v / a + a / j
    assert!(close(tr.duration_s(), 2.0 * (2.0 * t_move + 0.2), 1e-12));
    assert!(has_cruise(&tr) && p.t_j > 0.0 && p.t_c > 0.0);
    // Short: vmax not reached, amax still reached.
    let (tr, p) = check(&ptp(0.05, 2.0, 45.0, Some(2000.0), 0.1, 2));
    assert!(!has_cruise(&tr) && p.v_peak < 2.0 && p.a_peak == 45.0 && p.t_c > 0.0);
    let d = p.v_peak * (p.v_peak / 45.0 + 45.0 / 2000.0);
    assert!(close(d, 0.05, 1e-15));
    // Very short: neither reached.
    let (_, p) = check(&ptp(1e-4, 2.0, 45.0, Some(2000.0), 0.1, 2));
    assert!(p.a_peak < 45.0 && p.t_c == 0.0 && p.t_v == 0.0);
    let d = 2.0 * p.v_peak * (p.v_peak / 2000.0).sqrt();
    assert!(close(d, 1e-4, 1e-15));
    // vmax reached before amax: cruise with a reduced peak acceleration.
    let (_, p) = check(&ptp(0.4, 0.5, 45.0, Some(2000.0), 0.1, 2));
    assert!(p.v_peak == 0.5 && p.a_peak < 45.0 && p.t_v > 0.0);
}

#[test]
fn scurve_with_huge_jerk_is_the_trapezoid() {
    for d in [0.4, 0.05] {
        let t = ptp(d, 2.0, 45.0, None, 0.1, 2).build().unwrap();
        let s = ptp(d, 2.0, 45.0, Some(1e12), 0.1, 2).build().unwrap();
        assert!(close(t.duration_s(), s.duration_s(), 1e-9));
        for (a, b) in (0..1000).map(|i| (t.sample(i as f64 * 1e-3), s.sample(i as f64 * 1e-3))) {
            assert!(close(a.yd_m, b.yd_m, 1e-9) && close(a.vd_mps, b.vd_mps, 1e-6));
        }
    }
}

#[test]
fn sine_derivatives_and_duration() {
    let c = sine(0.1, 0.05, 2.0, 3);
    let tr = c.build().unwrap();
    assert_eq!((tr.duration_s(), c.span_m()), (1.5, (0.1 - 0.05, 0.1 + 0.05)));
    let h = 1e-6;
    for t in (1..300).map(|i| 1.5 * i as f64 / 300.0 - 2e-3) {
        let (m, s0, s1) = (tr.sample(t), tr.sample(t - h), tr.sample(t + h));
        assert_eq!(m.phase, Phase::Moving);
        assert!(close((s1.yd_m - s0.yd_m) / (2.0 * h), m.vd_mps, 1e-6));
        assert!(close((s1.vd_mps - s0.vd_mps) / (2.0 * h), m.ad_mps2, 1e-5));
    }
    // A soft start: at rest at the lower turning point, the velocity continuous.
    let start = tr.sample(0.0);
    assert!(close(start.yd_m, 0.05, 1e-15) && start.vd_mps == 0.0, "{start:?}");
    let omega = 2.0 * std::f64::consts::TAU;
    assert!(tr.sample(1e-4).vd_mps.abs() <= 0.05 * omega * omega * 1e-4, "v grows as A w^2 t");
    let peak = tr.sample(0.25);
    assert!(close(peak.yd_m, 0.15, 1e-15) && close(peak.vd_mps, 0.0, 1e-12));
    // It ends at rest where it started: no velocity step at the end either.
    assert!(tr.sample(1.5 - 1e-9).vd_mps.abs() < 1e-6);
    assert_eq!(tr.sample(1.5), rest(0.05));
}

#[test]
fn validation_names_the_field() {
    let mut bad_start = TrajectoryConfig::default();
    if let TrajectoryConfig::Trapezoid { start_m, .. } = &mut bad_start {
        *start_m = f64::NAN;
    }
    let (nan, inf) = (f64::NAN, f64::INFINITY);
    for (c, want) in [
        (ptp(0.4, 0.0, 45.0, None, 0.3, 2), "vmax_mps"),
        (ptp(0.4, 2.0, nan, None, 0.3, 2), "amax_mps2"),
        (ptp(0.4, 2.0, 45.0, None, 0.3, 0), "cycles"),
        (ptp(0.0, 2.0, 45.0, None, 0.3, 2), "distance_m"),
        (ptp(inf, 2.0, 45.0, None, 0.3, 2), "distance_m"),
        (ptp(0.4, 2.0, 45.0, None, -0.1, 2), "dwell_s"),
        (ptp(0.4, 2.0, 45.0, Some(-1.0), 0.3, 2), "jmax_mps3"),
        (ptp(0.4, 2.0, 45.0, Some(1.0), nan, 2), "dwell_s"),
        (ptp(1e10, 1e-300, 45.0, None, 0.3, 2), ""), // duration overflows
        (ptp(5e-324, 2.0, 1e-300, None, 0.0, 1), ""), // duration underflows
        (bad_start, "start_m"),
        (sine(nan, 0.1, 1.0, 1), "center_m"),
        (sine(0.0, 0.0, 1.0, 1), "amplitude_m"),
        (sine(0.0, 0.1, 0.0, 1), "freq_hz"),
        (sine(0.0, 0.1, 1.0, 0), "cycles"),
    ] {
        let Err(Error::InvalidValue { field, .. }) = c.build() else { panic!("{c:?}") };
        let want = if want.is_empty() { "trajectory".into() } else { format!("trajectory.{want}") };
        assert_eq!(field, want);
    }
}

#[test]
fn serde_round_trip_with_type_tag() {
    let s_curve = ptp(-0.1, 1.0, 10.0, Some(500.0), 0.0, 1);
    let all = [TrajectoryConfig::default(), s_curve.clone()];
    for c in all.into_iter().chain([sine(0.0, 0.1, 1.0, 2)]) {
        let json = serde_json::to_string(&c).unwrap();
        assert_eq!(serde_json::from_str::<TrajectoryConfig>(&json).unwrap(), c);
    }
    let s = serde_json::to_string(&s_curve).unwrap();
    assert!(s.starts_with(r#"{"type":"s-curve","start_m":-0.2,"#), "{s}");
    let json = r#"{"type":"trapezoid","start_m":-0.2,"distance_m":0.4,"vmax_mps":2,
        "amax_mps2":45,"dwell_s":0.3,"cycles":2}"#;
    let parsed: TrajectoryConfig = serde_json::from_str(json).unwrap();
    assert_eq!(parsed, TrajectoryConfig::default());
    let cruise = serde_json::to_string(&Phase::Cruise).unwrap();
    assert_eq!(cruise, r#""cruise""#);
    use Phase::*;
    assert_eq!([Accel, Cruise, Decel, Dwell, Moving].map(Phase::code), [0.0, 1.0, 2.0, 3.0, 4.0]);
    assert!(Phase::Moving.is_motion() && !Phase::Dwell.is_motion());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn moves_land_and_respect_limits(
        ld in -4.0f64..0.0, neg in any::<bool>(), lv in -4.0f64..0.5,
        la in -3.0f64..2.0, lj in -1.0f64..6.0, s_curve in any::<bool>(),
    ) {
        let d = if neg { -(10f64.powf(ld)) } else { 10f64.powf(ld) };
        let j = if s_curve { Some(10f64.powf(lj)) } else { None };
        check(&ptp(d, 10f64.powf(lv), 10f64.powf(la), j, 0.05, 2));
    }
}
