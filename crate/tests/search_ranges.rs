//! Every search range is derived from the record and printed with the candidate (issue
//! 18, item 6); a spectral peak outside the searched pitches is named as such, and the
//! cut-off the note advises does reach it.
#![cfg(not(target_arch = "wasm32"))] // native suite (`cargo test`); the wasm one is web.rs

use arclab::effects::Harmonic;
use arclab::identify::diagnosis::search::pitch_range;
use arclab::identify::{diagnose, prepare_measurement, EffectKind, IdentifyConfig, Signals};
use arclab::sim::plant::Effect;
use arclab::teach::mysteries::{experiment, measure};

fn signals(hidden: &[Effect], seed: u64, cutoff_hz: f64) -> Signals {
    let data = measure(experiment(hidden, seed)).expect("experiment runs");
    prepare_measurement(&data, &IdentifyConfig { cutoff_hz, ..IdentifyConfig::default() }).expect("prepares")
}

fn cogging(pitch_m: f64) -> Effect {
    Effect::Cogging(arclab::effects::Cogging {
        pitch_m,
        harmonics: vec![Harmonic { amplitude: 0.05, phase_rad: 0.3 }],
    })
}

#[test]
fn each_candidate_says_where_it_was_searched_and_the_range_moves_with_the_cutoff() {
    for cutoff in [50.0, 200.0] {
        let s = signals(&[], 66, cutoff);
        let d = diagnose(&s, &[], 5).expect("diagnoses");
        let r = pitch_range(&s);
        for c in &d.candidates {
            let searched = c.effect.candidate().is_some_and(|k| k.search != arclab::effects::Search::None);
            assert_eq!(c.searched_over.is_some(), searched, "{}", c.effect);
        }
        let cog = d.candidates.iter().find(|c| c.effect == EffectKind::Cogging).expect("cogging tried");
        let range = cog.searched_over.as_ref().expect("a pitch range");
        assert_eq!((range.lo, range.hi), (r.shortest_m, r.longest_m));
        // The words hold the numbers: "cogging pitch from <lo> to <hi> mm (... <fc> Hz filter ...)".
        let nums: Vec<f64> = range
            .text
            .trim_start_matches("cogging pitch from ")
            .split(' ')
            .filter_map(|w| w.parse().ok())
            .take(2)
            .collect();
        assert_eq!(nums.len(), 2, "{}", range.text);
        assert!((nums[0] / (r.shortest_m * 1e3) - 1.0).abs() < 0.01, "{}", range.text);
        assert!((nums[1] / (r.longest_m * 1e3) - 1.0).abs() < 0.01, "{}", range.text);
        assert!(range.text.contains(&format!("{cutoff:.0} Hz filter")), "{}", range.text);
        let text = arclab::identify::diagnosis::report::diagnosis_text(&d, &[], s.len());
        assert!(text.contains(&format!("searched: {}", range.text)), "{text}");
    }
    // A wider filter passes shorter pitches (2 v_rms / fc).
    let (a, b) = (pitch_range(&signals(&[], 66, 50.0)), pitch_range(&signals(&[], 66, 200.0)));
    assert!(b.shortest_m < 0.3 * a.shortest_m, "{a:?} {b:?}");
}

#[test]
fn a_peak_below_the_searched_pitches_is_named_and_the_advised_cutoff_finds_it() {
    for seed in [66, 67] {
        let hidden = [cogging(0.004)];
        let s = signals(&hidden, seed, 50.0);
        let d = diagnose(&s, &[], 5).expect("diagnoses");
        assert_ne!(
            d.verdict,
            Some(EffectKind::Cogging),
            "seed {seed}: a 4 mm pitch is outside the 50 Hz range"
        );
        let note = d.untested.iter().find(|n| n.contains("pitch below")).expect("the short pitches are said");
        let at =
            note.split("at a pitch of ").nth(1).expect("the peak is named").split(' ').next().unwrap_or("");
        let pitch_mm: f64 = at.parse().expect("a number of mm");
        assert!((pitch_mm - 4.0).abs() < 0.2, "seed {seed}: {note}");
        // The note's advice: the cut-off it names reaches the pitch, and cogging is found there.
        let advised: f64 = note
            .split("a cut-off of ")
            .nth(1)
            .and_then(|t| t.split(' ').next())
            .and_then(|v| v.parse().ok())
            .expect("a cut-off advised");
        let s = signals(&hidden, seed, advised);
        let d = diagnose(&s, &[], 5).expect("diagnoses");
        assert_eq!(d.verdict, Some(EffectKind::Cogging), "seed {seed} at {advised} Hz: {:?}", d.untested);
    }
    // Without a short-pitch force there is no peak to name.
    let d = diagnose(&signals(&[], 66, 50.0), &[], 5).expect("diagnoses");
    assert!(d.untested.iter().all(|n| !n.contains("largest peak")), "{:?}", d.untested);
}
