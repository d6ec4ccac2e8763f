//! Defects of the record are named, never turned into physics: a position jump (an
//! encoder re-zeroed, two logs joined), single-sample spikes, a frozen encoder and a
//! clipped input, put into the lab's mystery records, are found by the record-quality
//! stage with their kind, time and size, and left out of the fits: the verdict is the
//! rig's own (or the fit is refused with the cause), never another named effect.

use arclab::identify::data::measurement::Measurement;
use arclab::identify::data::quality::DefectKind;
use arclab::identify::{EffectKind, IdentifyConfig, Session};
use arclab::math::Rng;
use arclab::teach::mysteries::{mysteries, mystery_measurement};

/// A defect to put into a record.
#[derive(Debug, Clone, Copy)]
enum Inject {
    /// x shifted by `size` from a random sample on (a re-zero).
    Jump,
    /// x shifted by `size` at a third and at two thirds of the record (two re-zeros).
    Twice,
    /// The record's second half replaced by another run's (a join of two logs).
    Join,
    /// `count` single-sample spikes of `size` at random samples.
    Spikes,
    /// x held for `hold_s` from a random moving sample, then back (the encoder catches up).
    Frozen,
    /// u clipped at the given quantile of |u|.
    Clip,
}

impl Inject {
    const ALL: [Inject; 6] =
        [Inject::Jump, Inject::Twice, Inject::Join, Inject::Spikes, Inject::Frozen, Inject::Clip];

    fn kind(self) -> DefectKind {
        match self {
            Inject::Jump | Inject::Twice => DefectKind::Rezero,
            Inject::Join => DefectKind::Join,
            Inject::Spikes => DefectKind::Spike,
            Inject::Frozen => DefectKind::Frozen,
            Inject::Clip => DefectKind::Clipped,
        }
    }
}

/// Puts `what` into `m` at random places and sizes (`other`: another run of the same
/// rig, for a join); returns what was done, in words.
fn inject(m: &mut Measurement, other: &Measurement, what: Inject, rng: &mut Rng) -> String {
    let n = m.x_m.len();
    let pick = |rng: &mut Rng, lo: f64, hi: f64| lo + (hi - lo) * rng.uniform();
    let sign = |rng: &mut Rng| if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
    match what {
        Inject::Jump => {
            let at = pick(rng, 0.2, 0.8) * n as f64;
            let size = sign(rng) * pick(rng, 1e-3, 8e-3);
            m.x_m[at as usize..].iter_mut().for_each(|x| *x += size);
            format!("jump {size:.4} m at sample {}", at as usize)
        }
        Inject::Twice => {
            let size = pick(rng, 2e-3, 8e-3);
            for c in [n / 3, 2 * n / 3] {
                m.x_m[c..].iter_mut().for_each(|x| *x += size);
            }
            format!("two re-zeros of {size:.4} m")
        }
        Inject::Join => {
            // From a random sample of the second half on, the other run's samples from
            // a quarter of the record earlier on (its own positions: both logs in the
            // stage's coordinate, at another phase of the experiment).
            let c = ((0.5 + 0.3 * rng.uniform()) * n as f64) as usize;
            let from = c - n / 4;
            m.x_m[c..].copy_from_slice(&other.x_m[from..from + n - c]);
            m.u_v[c..].copy_from_slice(&other.u_v[from..from + n - c]);
            format!("joined at sample {c} to another run from its sample {from}")
        }
        Inject::Spikes => {
            let count = 1 + (rng.uniform() * 15.0) as usize;
            let size = pick(rng, 0.5e-3, 3e-3);
            for _ in 0..count {
                let k = 10 + (rng.uniform() * (n - 20) as f64) as usize;
                m.x_m[k] += sign(rng) * size;
            }
            format!("{count} spikes of {size:.4} m")
        }
        Inject::Frozen => {
            let dt = m.t_s[1] - m.t_s[0];
            let hold = (pick(rng, 0.03, 0.2) / dt) as usize;
            // A start where the carriage moves (faster than 20 mm/s), so the encoder has
            // something to miss.
            let moving: Vec<usize> = (1..n - hold - 1)
                .filter(|&k| ((m.x_m[k + 1] - m.x_m[k - 1]) / (2.0 * dt)).abs() > 0.02)
                .collect();
            let k = moving[(rng.uniform() * moving.len() as f64) as usize % moving.len()];
            let x0 = m.x_m[k];
            m.x_m[k..k + hold].iter_mut().for_each(|x| *x = x0);
            format!("frozen {:.3} s at sample {k}", hold as f64 * dt)
        }
        Inject::Clip => {
            let mut a: Vec<f64> = m.u_v.iter().map(|u| u.abs()).collect();
            a.sort_by(f64::total_cmp);
            let q = pick(rng, 0.7, 0.97);
            let level = a[(q * (n - 1) as f64) as usize];
            m.u_v.iter_mut().for_each(|u| *u = u.clamp(-level, level));
            format!("clipped at {level:.4} V (the {:.0} % quantile of |u|)", 100.0 * q)
        }
    }
}

/// What the identification makes of a record.
#[derive(Debug)]
struct Outcome {
    /// The kinds of defect found.
    found: Vec<DefectKind>,
    /// The verdict, or the refusal's message.
    verdict: Result<Option<EffectKind>, String>,
}

fn identify(m: Measurement) -> Outcome {
    let mut s = Session::new(m, IdentifyConfig::default()).expect("a valid record");
    let found = s.quality().defects.iter().map(|d| d.kind).collect();
    let verdict = s.diagnosis(&[]).map(|d| d.verdict).map_err(|e| e.to_string());
    Outcome { found, verdict }
}

/// The mystery rig's answer as the diagnosis names it (the first hidden effect).
fn answer(name: &str) -> Option<EffectKind> {
    let m = mysteries().into_iter().find(|m| m.name == name).expect("a mystery");
    m.answer.first().map(|a| EffectKind::parse(a).expect("a catalogue name"))
}

#[test]
fn the_lab_s_own_records_have_no_defect() {
    // Every mystery rig, three seeds: the stage finds nothing in a clean record, so it
    // changes nothing in it (the signals are those of the plain filter, to the bit).
    for m in mysteries() {
        for seed in 1..=3 {
            let data = mystery_measurement(m.name, seed).expect("mystery");
            let s = Session::new(data, IdentifyConfig::default()).expect("prepares");
            assert!(s.quality().is_clean(), "{} seed {seed}: {:?}", m.name, s.quality().defects);
            assert_eq!(s.signals().spoiled_count(), 0);
        }
    }
}

#[test]
fn the_reproducers_are_named_and_never_a_verdict() {
    // The cases on the honest rig (nothing hidden: the verdict is none).
    let clean = || mystery_measurement("honest-rig", 1).expect("mystery");
    let dt = 2e-4;

    // An encoder frozen for 100 ms while the carriage moves (was: verdict delay, mass 3.3x low).
    let mut m = clean();
    let k = (0..m.x_m.len() - 600)
        .find(|&k| k > 20_000 && ((m.x_m[k + 1] - m.x_m[k - 1]) / (2.0 * dt)).abs() > 0.05)
        .expect("moves");
    let x0 = m.x_m[k];
    m.x_m[k..k + 500].iter_mut().for_each(|x| *x = x0);
    let mut s = Session::new(m, IdentifyConfig::default()).expect("prepares");
    let q = s.quality().clone();
    assert_eq!(q.defects.len(), 1, "{:?}", q.defects);
    let d = &q.defects[0];
    assert_eq!(d.kind, DefectKind::Frozen);
    assert!((d.end_s - d.start_s - 0.1).abs() < 2.0 * dt, "{} to {}", d.start_s, d.end_s);
    assert!(q.excluded_fraction > 0.005 && q.excluded_fraction < 0.03, "{}", q.excluded_fraction);
    let diag = s.diagnosis(&[]).expect("diagnoses");
    assert_eq!(diag.verdict, None);
    let mass = diag.fit.params[&arclab::identify::Param::MASS];
    assert!((mass - 0.2).abs() < 0.004, "mass {mass}");
    assert!(
        arclab::identify::diagnosis::report::diagnosis_text(diag, &[], 0).contains("frozen encoder from t =")
    );

    // Fifteen single-sample 2 mm spikes (was: payload with mass ratio 0.015).
    let mut m = clean();
    let mut rng = Rng::new(7);
    let mut at: Vec<usize> = (0..15).map(|_| 100 + (rng.uniform() * 75_000.0) as usize).collect();
    at.sort_unstable();
    at.dedup_by(|a, b| a.abs_diff(*b) < 10);
    for &k in &at {
        m.x_m[k] += 2e-3;
    }
    let o = identify(m);
    assert_eq!(o.found, vec![DefectKind::Spike; at.len()]);
    assert_eq!(o.verdict, Ok(None));

    // x jumping 5.9 mm twice while the motion runs on (was: ripple, half the mass):
    // re-zeros, undone.
    let mut m = clean();
    let n = m.x_m.len();
    for c in [n / 3, 2 * n / 3] {
        m.x_m[c..].iter_mut().for_each(|x| *x += 5.9e-3);
    }
    let o = identify(m);
    assert_eq!(o.found, vec![DefectKind::Rezero; 2]);
    assert_eq!(o.verdict, Ok(None));

    // Two logs joined: from the middle on, another run of the rig from a quarter of
    // the record earlier on.
    let mut m = clean();
    let other = mystery_measurement("honest-rig", 2).expect("mystery");
    m.x_m[n / 2..].copy_from_slice(&other.x_m[n / 4..n / 4 + n - n / 2]);
    m.u_v[n / 2..].copy_from_slice(&other.u_v[n / 4..n / 4 + n - n / 2]);
    let o = identify(m);
    assert_eq!(o.found, vec![DefectKind::Join]);
    assert_eq!(o.verdict, Ok(None));

    // u clipped at a level for 30 % of the samples (was: no warning, mass 3.6x low):
    // the clipped stretches spoil most of the record, so the fit is refused, naming why.
    let mut m = clean();
    let mut a: Vec<f64> = m.u_v.iter().map(|u| u.abs()).collect();
    a.sort_by(f64::total_cmp);
    let level = a[(0.7 * a.len() as f64) as usize];
    m.u_v.iter_mut().for_each(|u| *u = u.clamp(-level, level));
    let o = identify(m);
    assert_eq!(o.found, vec![DefectKind::Clipped; 2]);
    let why = o.verdict.expect_err("refused");
    assert!(
        why.contains("clipped input: u sits at") && why.contains("log the input before its limit"),
        "{why}"
    );
}

#[test]
fn injected_defects_never_become_a_named_effect() {
    // Rigs with known answers, every defect at random places and sizes: the verdict is
    // the clean record's (which is the rig's answer), none, or a refusal naming the
    // defects. (Three rigs on two seeds, and two more rigs on seeds not used elsewhere.)
    let cases = [
        ("honest-rig", 2u64),
        ("honest-rig", 3),
        ("bumpy-road", 2),
        ("bumpy-road", 3),
        ("uphill", 2),
        ("uphill", 3),
        ("uneven-push", 5),
        ("heavy-lunch", 6),
    ];
    // Found, and: the rig's verdict; no verdict; refused with the cause.
    let mut counts = [0usize; 3];
    for (rig, seed) in cases {
        let clean = mystery_measurement(rig, seed).expect("mystery");
        let want = identify(clean.clone()).verdict.expect("the clean record is diagnosed");
        assert_eq!(want, answer(rig), "{rig} seed {seed}: the clean record's verdict");
        let other = mystery_measurement(rig, seed + 10).expect("mystery");
        for what in Inject::ALL {
            let mut rng = Rng::new(seed * 97 + what as u64);
            let mut m = clean.clone();
            let done = inject(&mut m, &other, what, &mut rng);
            let o = identify(m);
            let case = format!("{rig} seed {seed}, {done}: found {:?}, verdict {:?}", o.found, o.verdict);
            assert!(o.found.contains(&what.kind()), "{case}");
            match &o.verdict {
                Ok(v) if *v == want => counts[0] += 1,
                Ok(None) => counts[1] += 1,
                Err(why) if why.contains("defects spoil") => counts[2] += 1,
                _ => panic!("a defect became physics: {case} (the rig's answer: {want:?})"),
            }
        }
    }
    eprintln!(
        "injected defects: {} found with the rig's own verdict, {} found with no verdict, {} refused with the cause",
        counts[0], counts[1], counts[2]
    );
    assert_eq!(counts.iter().sum::<usize>(), cases.len() * Inject::ALL.len());
}
