//! The model page's views against properties they must have: a position spectrum peaks
//! at one over the pitch, white noise stays inside its 99 % band, the true model's
//! windowed simulation reproduces the measured motion, a perfect prediction fits 100 %.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::identify::data::measurement::{parse_csv, Measurement};
use arclab::identify::views::analyse::{
    autocorrelation, band_99, cross_correlation, envelope, fit_percent, page_views, position_spectrum,
    time_spectrum, Analysis, Direction, DEFAULT_WINDOW_S,
};
use arclab::identify::{candidates_named, EffectKind, IdentifyConfig, Session};
use arclab::math::Rng;
use arclab::sim::export::write_trace_csv;
use arclab::teach::mysteries::mystery_measurement;

/// The page's analysis of `m` with `effects`, through the identification's session.
fn analyse(m: &Measurement, effects: &[&str]) -> Analysis {
    let mut session = Session::new(m.clone(), IdentifyConfig::default()).expect("prepares");
    let effects = candidates_named(effects).expect("known effects");
    session.analysis(&effects, DEFAULT_WINDOW_S).expect("analyses").clone()
}

#[test]
fn a_perfect_prediction_fits_100_percent_and_the_mean_0() {
    let y: Vec<f64> = (0..500).map(|k| (k as f64 * 0.01).sin()).collect();
    assert!((fit_percent(&y, &y) - 100.0).abs() < 1e-12);
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    assert!(fit_percent(&y, &vec![mean; y.len()]).abs() < 1e-9);
}

#[test]
fn position_spectrum_of_a_periodic_residual_peaks_at_one_over_the_pitch() {
    // Back-and-forth sweeps over 100 mm, residual sin(2 pi x / 7 mm) plus a little noise.
    let pitch_m = 0.007;
    let dt = 2e-4;
    let mut rng = Rng::new(3);
    let (mut x, mut v, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..60_000 {
        let t = k as f64 * dt;
        let w = std::f64::consts::TAU * 0.5;
        let xk = 0.05 * (w * t).sin();
        x.push(xk);
        v.push(0.05 * w * (w * t).cos());
        r.push(0.02 * (std::f64::consts::TAU * xk / pitch_m).sin() + 0.002 * rng.normal());
    }
    for dir in [Direction::Both, Direction::Positive, Direction::Negative] {
        let s = position_spectrum(&x, &v, &r, dir, 2000.0).expect("spectrum");
        let expected = 1.0 / pitch_m;
        let resolution = 1.0 / 0.1;
        assert!(
            (s.peak_freq - expected).abs() < resolution,
            "{dir:?}: peak at {} cycles/m, expected {expected}",
            s.peak_freq
        );
        let peak = s.amplitude_v.iter().copied().fold(0.0, f64::max);
        assert!((peak - 0.02).abs() < 0.004, "{dir:?}: amplitude {peak} V, expected 0.02 V");
    }
}

#[test]
fn time_spectrum_peaks_at_the_frequency_of_a_sinusoid() {
    let dt = 2e-4;
    let r: Vec<f64> =
        (0..50_000).map(|k| 0.01 * (std::f64::consts::TAU * 37.0 * k as f64 * dt).sin()).collect();
    let s = time_spectrum(&r, dt, 200.0);
    assert!((s.peak_freq - 37.0).abs() < 1.0, "peak at {} Hz", s.peak_freq);
    assert!(*s.freq.last().expect("frequencies") <= 200.0);
}

#[test]
fn autocorrelation_of_white_noise_stays_inside_the_99_percent_band() {
    let mut rng = Rng::new(11);
    let n = 20_000;
    let y: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
    let acf = autocorrelation(&y, 1000);
    assert!((acf[0] - 1.0).abs() < 1e-12);
    let band = band_99(n);
    assert!((band - 2.576 / (n as f64).sqrt()).abs() < 1e-15);
    let inside = acf[1..].iter().filter(|c| c.abs() <= band).count() as f64 / 1000.0;
    assert!(inside >= 0.975, "{:.1} % of lags inside the band", 100.0 * inside);
    // A lagged copy shows at its lag in the cross-correlation.
    let lagged: Vec<f64> = (0..n).map(|k| if k >= 5 { y[k - 5] } else { 0.0 }).collect();
    let xcf = cross_correlation(&lagged, &y, 20);
    let best = xcf.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map(|(i, _)| i as i64 - 20);
    assert_eq!(best, Some(5));
}

#[test]
fn envelope_keeps_extremes_on_a_shared_axis() {
    let t: Vec<f64> = (0..10_000).map(|k| k as f64).collect();
    let mut y = vec![0.0; 10_000];
    y[4321] = 5.0;
    y[777] = -3.0;
    let e = envelope(&t, &[&y, &t], 0.0, 9999.0, 100);
    assert_eq!(e.t_s.len(), 200);
    assert_eq!(e.series[0].len(), 200);
    assert!(e.series[0].contains(&5.0) && e.series[0].contains(&-3.0));
}

#[test]
fn the_true_model_reproduces_the_motion_and_the_missing_effect_does_not() {
    // honest-rig's truth is the base model: its windowed simulation must follow x.
    let m = mystery_measurement("honest-rig", 1).expect("mystery");
    let a = analyse(&m, &[]);
    assert_eq!(a.diagnosis.verdict, None);
    assert_eq!(a.prediction.diverged_windows, 0);
    assert!(a.summary.motion_fit_percent > 99.0, "motion fit {:.3} %", a.summary.motion_fit_percent);
    assert!(a.summary.motion_error_rms_m < 20e-6, "position error {:.2e} m", a.summary.motion_error_rms_m);
    assert!(a.summary.force_fit_percent > 95.0, "force fit {:.2} %", a.summary.force_fit_percent);

    // bumpy-road lacks cogging: the base model drifts more, adding cogging fixes it.
    let m = mystery_measurement("bumpy-road", 1).expect("mystery");
    let mut session = Session::new(m, IdentifyConfig::default()).expect("prepares");
    let base = session.analysis(&[], DEFAULT_WINDOW_S).expect("base").clone();
    assert_eq!(base.diagnosis.verdict, Some(EffectKind::Cogging));
    let fixed = session.analysis(&[EffectKind::Cogging], DEFAULT_WINDOW_S).expect("with cogging").clone();
    assert!(fixed.summary.residual_rms_v < 0.2 * base.summary.residual_rms_v);
    assert!(fixed.summary.motion_error_rms_m < 0.5 * base.summary.motion_error_rms_m);
    assert!(fixed.summary.motion_error_rms_m < 20e-6, "{:.2e} m", fixed.summary.motion_error_rms_m);

    // The page's views: the position spectrum of the base residual peaks at 50 /m.
    let v = page_views(session.signals(), &base);
    assert_eq!(session.page_views(&[], DEFAULT_WINDOW_S).expect("views"), v, "the session's views, kept");
    let pos = v.spectra.position_both.as_ref().expect("position spectrum");
    assert!((pos.peak_freq - 50.0).abs() < 10.0, "peak at {} cycles/m", pos.peak_freq);
    assert!(v.scatter.residual_v.len() <= 4000 && v.scatter.residual_v.len() > 3000);
    assert!(v.overview.t_s.len() <= 3000);
    for series in &v.overview.series {
        assert!(series.iter().all(|x| x.is_finite()));
    }
    let c = &v.correlations;
    assert!(c.acf[1] > 5.0 * c.band, "the cogging residual is correlated: {} vs band {}", c.acf[1], c.band);
    let json = serde_json::to_string(&v).expect("serialises");
    assert!(!json.contains("null") || json.contains("\"ambiguity\":null"));
}

#[test]
fn a_run_exported_by_the_lab_loads_as_a_measurement() {
    let mut c = arclab::teach::presets::config_for("paper-high-speed", "dcarc").expect("preset");
    c.duration_s = Some(1.0);
    let (trace, _) = arclab::sim::run::simulate(c).expect("runs");
    let mut out = Vec::new();
    write_trace_csv(&trace, &["arclab page export, controller dcarc".into()], &mut out).expect("writes");
    let text = String::from_utf8(out).expect("utf-8");
    let m = parse_csv(&text).expect("the page's CSV parses as a measurement");
    assert_eq!(m.len(), trace.len());
    assert!(m.v_mps.is_some() && m.yd_m.is_some());
    let a = analyse(&m, &[]);
    assert!(a.summary.force_fit_percent.is_finite());
}

/// The motion windows run the real plant: the fitted model is converted to a
/// `plant::Rig` (`identify::rig::to_rig`) and simulated by `plant::Plant`. Before, the
/// page had a force law and an integrator of its own (`ForceModel`, symplectic Euler,
/// deleted). Its figures, measured on these mysteries (seed 1, 0.1 s windows) at commit
/// 3115481 before the deletion: the plant must give a motion fit within 0.05
/// percentage points of them (or better) and a position error no more than 10 % above
/// theirs. (Since, the payload candidate's column is filtered as the input is: heavy-lunch's
/// motion fit rose from 99.06 to 99.96 %.)
/// (Presliding is left out: the old law had no bristle damping, the plant's LuGre
/// does, and its error fell from 32.0 to 5.9 um.)
#[test]
fn the_plant_driven_motion_windows_match_the_old_force_law() {
    let old: [(&str, &[&str], f64, f64); 6] = [
        ("honest-rig", &[], 99.9553, 9.3130e-6),
        ("bumpy-road", &["cogging"], 99.9496, 1.0502e-5),
        ("uneven-push", &["ripple"], 99.9513, 1.0142e-5),
        ("heavy-lunch", &["payload"], 99.0643, 1.9487e-4),
        ("one-way-street", &["asymmetry"], 99.9612, 8.0762e-6),
        ("bumpy-uphill", &["cogging", "offset"], 99.9462, 1.1199e-5),
    ];
    for (name, effects, fit_old, err_old) in old {
        let m = mystery_measurement(name, 1).expect("mystery");
        let a = analyse(&m, effects);
        let (fit, err) = (a.summary.motion_fit_percent, a.summary.motion_error_rms_m);
        println!("{name} {effects:?}: fit {fit:.4} % (old {fit_old}), error {err:.4e} m (old {err_old:e})");
        assert_eq!(a.summary.diverged_windows, 0, "{name}");
        assert!(fit >= fit_old - 0.05, "{name}: motion fit {fit} %, old {fit_old} %");
        assert!(err <= 1.1 * err_old, "{name}: error {err:e} m, old {err_old:e} m");
    }
}

#[test]
fn the_overview_leaves_gaps_where_a_defect_spoils_the_record() {
    // Three 2 mm position spikes: the stage names them and leaves their stretches out of
    // the fits; the page's overview draws no prediction or residual there (the spike's
    // residual is the spike, not the model's miss), and the measured input whole.
    let mut m = mystery_measurement("honest-rig", 3).expect("mystery");
    let n = m.x_m.len();
    let at = [n / 5, n / 2, 4 * n / 5];
    for &k in &at {
        m.x_m[k] += 2e-3;
    }
    let mut session = Session::new(m, IdentifyConfig::default()).expect("prepares");
    let v = session.page_views(&[], DEFAULT_WINDOW_S).expect("views");
    let gaps = |i: usize| v.overview.series[i].iter().filter(|x| x.is_nan()).count();
    assert!(gaps(1) > 0 && gaps(2) > 0, "prediction and residual gaps: {} {}", gaps(1), gaps(2));
    assert_eq!((gaps(0), gaps(3), gaps(4)), (0, 0, 0), "measured u, measured x and model x are whole");
    // Every gap lies near a spike (within the filter's reach, 3 / 50 Hz = 60 ms, and a bucket).
    let t_spike: Vec<f64> = at.iter().map(|&k| k as f64 * 2e-4).collect();
    for (t, r) in v.overview.t_s.iter().zip(&v.overview.series[2]) {
        if r.is_nan() {
            assert!(t_spike.iter().any(|ts| (t - ts).abs() < 0.1), "a gap at t = {t} s, no spike near");
        } else {
            assert!(r.is_finite());
        }
    }
}
