//! The lessons, in teaching order ([`LESSONS`]): each a setup of both slots, a claim,
//! a "Why" that names the mechanism the run isolates, and the counterfactual that
//! removes it (`crate/tests/lessons.rs` runs both and requires the claim to hold and
//! the gap to close, or open, as the counterfactual says).
//!
//! No text here quotes a figure of a run: the verdict and the counterfactual's sentence
//! are rendered from the runs ([`crate::teach::lessons::Lesson::evaluate`],
//! [`crate::teach::lessons::Lesson::judge_counterfactual`]).

use crate::error::{Error, Result};
use crate::teach::lessons::{Claim, Counterfactual, Expect, Figure, Lesson, Slot};

const DCARC: Slot = Slot { controller: "dcarc", sets: &[], label: "DCARC" };
const PID: Slot = Slot { controller: "pid", sets: &[], label: "PID" };
const PID_FF: Slot = Slot { controller: "pid-ff", sets: &[], label: "PID + FF" };
const ARC_LUGRE: Slot = Slot { controller: "arc-lugre", sets: &[], label: "ARC-LuGre" };

/// The payload run: 0.3 m back and forth at 1 m/s, 20 m/s^2, 10 cycles (11 s), the mass
/// doubled at 2.75 s: within the 10 V amplifier at full acceleration with twice the mass.
const PAYLOAD_RUN: &[&str] = &[
    r#"trajectory={"type":"trapezoid","start_m":-0.15,"distance_m":0.3,"vmax_mps":1.0,"amax_mps2":20.0,"dwell_s":0.2,"cycles":10}"#,
    "rig.payload.time_s=2.75",
    "rig.payload.mass_ratio=2",
];

/// The drift run: a 0.1 m sine at 2 Hz for 8 s with a 0.5 ms current-loop lag that the
/// controllers' model does not hold.
const PROJECTION_RUN: &[&str] = &[
    r#"trajectory={"type":"sine","center_m":0.0,"amplitude_m":0.1,"freq_hz":2.0,"cycles":16}"#,
    "rig.current_lag_s=0.0005",
];

/// The 5 Hz disturbance of the equal-gain lesson.
const SINE_DISTURBANCE: &[&str] =
    &["rig.disturbance.step_v=0", "rig.disturbance.sine_v=0.5", "rig.disturbance.sine_freq_hz=5"];

/// The rig's LuGre friction made what DCARC's static model holds: bristles a hundred
/// times stiffer and undamped (no presliding to speak of), no Stribeck excess, and the
/// Coulomb level of DCARC's initial Af-hat.
const STATIC_FRICTION_RIG: &[&str] = &[
    "rig.lugre.sigma0_v_per_m=700000",
    "rig.lugre.sigma1_v_s_per_m=0",
    "rig.lugre.alpha1_v=0",
    "rig.lugre.alpha0_v=0.15",
];

/// Every lesson, in teaching order.
pub const LESSONS: &[Lesson] = &[
    Lesson {
        id: "pid-vs-dcarc",
        title: "PID against DCARC at 2 m/s",
        look_at: "The tracking error during each acceleration, and the control input's parts: DCARC's ua against PID's P, I and D.",
        question: "Both loops have the same feedback bandwidth. Which makes the smaller error while the stage accelerates at 45 m/s², and why?",
        preset: "paper-high-speed",
        shared: &[],
        slots: [DCARC, PID],
        plots: &["error", "control"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 3.0 },
        why: "DCARC's model compensation ua = m̂ ÿd + B̂ ẏd + Âf Sf(ẏd) − D̂₀ is a feed-forward built from the desired trajectory: it supplies the force the motion needs before any error appears. PID has the same feedback (kp = kₛ k₁, kd = kₛ) but must first make an error to push. Give PID the same feed-forward (PID + FF) and the gap closes.",
        counterfactual: Counterfactual {
            mechanism: "feed-forward built from the desired trajectory",
            change: "with PID given the same feed-forward (PID + FF)",
            shared: &[],
            sets: [&[], &[]],
            replace: [None, Some(PID_FF)],
            expect: Expect::Closes { factor: 1.1 },
        },
    },
    Lesson {
        id: "feedforward-right-model",
        title: "Feed-forward is enough while the model is right",
        look_at: "The error traces of both slots, and DCARC's estimates against the rig's true values (dashed).",
        question: "PID + FF carries DCARC's initial estimates as a fixed model. On the nominal rig, what does DCARC's adaptation add?",
        preset: "paper-high-speed",
        shared: &[],
        slots: [DCARC, PID_FF],
        plots: &["error", "estimate"],
        window_s: None,
        claim: Claim::Comparable { figure: Figure::RmsError, factor: 1.3 },
        why: "While the model is right, the fixed feed-forward and the adaptive one are the same force, and adaptation has nothing to learn. It pays only when the model is wrong: start both from half the true mass and DCARC's m̂ learns the mass while PID + FF keeps the wrong one, so a gap opens.",
        counterfactual: Counterfactual {
            mechanism: "the model is right",
            change: "with both models starting from half the true mass",
            shared: &[],
            sets: [&["controller.theta0=[0.06,0.16,0.15,0]"], &["controller.ff_mass_v_s2_per_m=0.06"]],
            replace: [None, None],
            expect: Expect::Opens { factor: 2.0 },
        },
    },
    Lesson {
        id: "payload-adaptation",
        title: "The model goes wrong: a payload doubles the mass",
        look_at: "The error after t = 2.75 s, and m̂ climbing to the new mass (dashed).",
        question: "At t = 2.75 s the moving mass doubles. Which controller's error comes back down, and what does m̂ do?",
        preset: "paper-high-speed",
        shared: PAYLOAD_RUN,
        slots: [DCARC, PID_FF],
        plots: &["error", "estimate"],
        window_s: Some([5.5, 11.0]),
        claim: Claim::ASmallerBy { figure: Figure::RmsError, factor: 3.0 },
        why: "After the mass step DCARC's m̂ adapts on every acceleration (its regressor, the desired acceleration, excites it), and its feed-forward becomes right again; PID + FF keeps the old mass, so every acceleration leaves half the inertial force to the feedback. Without the mass step the two are alike.",
        counterfactual: Counterfactual {
            mechanism: "the mass step",
            change: "without the mass step",
            shared: &["rig.payload.mass_ratio=1"],
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Closes { factor: 1.2 },
        },
    },
    Lesson {
        id: "low-speed-friction",
        title: "Friction at low speed: the reversal",
        look_at: "The error around the reversal at t = 6.04 s, the bristle state z and its estimate ẑ.",
        question: "At 2 mm/s the friction force changes sign at every reversal through presliding. Which model of friction copes?",
        preset: "paper-low-speed-2",
        shared: &[],
        slots: [ARC_LUGRE, DCARC],
        plots: &["error", "friction", "control"],
        window_s: Some([5.95, 6.45]),
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 3.0 },
        why: "ARC-LuGre carries the LuGre model with an observer of the bristle state z, so it knows the presliding bristles, their spring and their damping, through the reversal; DCARC's Âf Sf(ẏd) flips at once while the real friction follows the bristles, and its D̂₀ integral is slow (time constant kₛ / Γ₄). Make the bristles stiff and undamped, in the rig and in ARC-LuGre's model, and the gap closes.",
        counterfactual: Counterfactual {
            mechanism: "presliding bristles",
            change: "with the bristles made stiff and undamped in the rig and in ARC-LuGre's model (no presliding)",
            shared: &["rig.lugre.sigma0_v_per_m=700000", "rig.lugre.sigma1_v_s_per_m=0"],
            sets: [&["controller.lugre.sigma0_v_per_m=700000", "controller.lugre.sigma1_v_s_per_m=0"], &[]],
            replace: [None, None],
            // Both figures are then at the laser's chatter level, and which count a sample
            // falls on moves them: ARC-LuGre's is 0.264 / 0.151 / 0.264 um at 16 / 64 / 256
            // plant sub-steps (DCARC's 0.181-0.184), a ratio of 0.83x to 1.46x, against
            // the claim's 15.7x. The factor holds that spread.
            expect: Expect::Closes { factor: 1.6 },
        },
    },
    Lesson {
        id: "robust-vs-adaptive",
        title: "The robust term at equal loop gain",
        look_at: "The error under a 5 Hz disturbance of 0.5 V, and the control input's parts.",
        question: "AC adapts like DCARC but has no robust term uₛ₂; here its kₛ₁ is raised to DCARC's whole kₛ = kₛ₁ + kₛ₂. Under a 5 Hz disturbance that no term of the model holds, which makes the smaller error?",
        preset: "paper-high-speed",
        shared: SINE_DISTURBANCE,
        slots: [DCARC, Slot { controller: "ac", sets: &["controller.ks1_v_s_per_m=600"], label: "AC (kₛ₁ = kₛ)" }],
        plots: &["error", "control", "estimate"],
        window_s: None,
        claim: Claim::Comparable { figure: Figure::MaxError, factor: 1.1 },
        why: "In this lab the robust term uₛ₂ = −kₛ₂ p is linear: it is loop gain. Adaptation cannot learn a 5 Hz disturbance, so what attenuates it is the loop gain kₛ, and at equal loop gain AC's error is DCARC's. Take AC's gain back to kₛ₁ alone, without the robust term's share, and a gap opens. What AC still lacks is the projection (the next lesson).",
        counterfactual: Counterfactual {
            mechanism: "loop gain",
            change: "with AC's gain back to kₛ₁ alone (no robust term's share)",
            shared: &[],
            sets: [&[], &["controller.ks1_v_s_per_m=200"]],
            replace: [None, None],
            expect: Expect::Opens { factor: 2.0 },
        },
    },
    Lesson {
        id: "projection-drift",
        title: "The projection keeps the estimates physical",
        look_at: "m̂ of both slots against its projection bounds (0.05 to 0.5), the error, and the control input against the 10 V amplifier, with a 0.5 ms current-loop lag the model does not hold.",
        question: "Both slots run DCARC with Γm raised to 100; B's projection is switched off. The amplifier's current loop lags 0.5 ms, which no term of the model holds. Where does each m̂ go, and what does it cost?",
        preset: "paper-high-speed",
        shared: PROJECTION_RUN,
        slots: [
            Slot { controller: "dcarc", sets: &["controller.gamma=[100,10,1,2000]"], label: "DCARC" },
            Slot {
                controller: "dcarc",
                sets: &["controller.gamma=[100,10,1,2000]", "controller.projection=false"],
                label: "DCARC, no projection",
            },
        ],
        plots: &["error", "estimate", "control"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::RmsError, factor: 1.3 },
        why: "This lesson is about the current-loop lag and the saturation it brings: the lag makes both loops oscillate into the amplifier, with projection or without (the time clipped is above). Between the clips the adaptation reads the lagging force as a lighter carriage: unprojected, m̂ is driven through its lower bound to a negative mass and the model compensation then pushes the wrong way during each acceleration; the projection stops m̂ at its bound (eq. 16). Without the lag neither loop oscillates and the projection changes nothing.",
        counterfactual: Counterfactual {
            mechanism: "current-loop lag",
            change: "without the current-loop lag",
            shared: &["rig.current_lag_s=null"],
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Closes { factor: 1.05 },
        },
    },
    Lesson {
        id: "disturbance-rejection",
        title: "A constant disturbance: D̂₀ against fixed feedback",
        look_at: "The error at the last stop, after a 1 V step at t = 0.5 s, and D̂₀.",
        question: "DRC has DCARC's feedback but adapts nothing. After a constant push of 1 V, whose error at a stop returns to the encoder's count?",
        preset: "paper-high-speed",
        shared: &["rig.disturbance.step_v=1.0"],
        slots: [DCARC, Slot { controller: "drc", sets: &[], label: "DRC" }],
        plots: &["error", "estimate"],
        window_s: Some([1.5, 2.57]),
        claim: Claim::ASmallerBy { figure: Figure::SteadyStopError, factor: 3.0 },
        why: "D̂₀ integrates p and takes the constant push over with time constant kₛ / Γ₄; DRC holds the error d / (kₛ k₁) for as long as the push lasts. Without the push the two loops hold the stop alike.",
        counterfactual: Counterfactual {
            mechanism: "constant push",
            change: "without the 1 V step",
            shared: &["rig.disturbance.step_v=0"],
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Closes { factor: 1.1 },
        },
    },
    Lesson {
        id: "real-stage",
        title: "What the real stage adds: cogging, ripple, vibration, noise",
        look_at: "The error of both slots with the paper's named imperfections switched on.",
        question: "With cogging, force ripple, carriage vibration and sensor noise switched on, does DCARC's lead over PID survive?",
        preset: "paper-high-speed",
        shared: &["rig.cogging=on", "rig.ripple=on", "rig.vibration=on", "sensor.noise_std_m=2e-7"],
        slots: [DCARC, PID],
        plots: &["error", "control"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 3.0 },
        why: "Cogging and ripple are forces periodic in position, vibration and noise enter through the measurement: no term of either model holds them, and both loops take them with the same feedback. DCARC's lead is still its feed-forward from the desired trajectory: give PID the same feed-forward (PID + FF) and the gap closes. Switch the effects off one by one in the rig panel to see each one's share.",
        counterfactual: Counterfactual {
            mechanism: "feed-forward",
            change: "with PID given the same feed-forward (PID + FF)",
            shared: &[],
            sets: [&[], &[]],
            replace: [None, Some(PID_FF)],
            expect: Expect::Closes { factor: 1.2 },
        },
    },
    Lesson {
        id: "sensor-noise",
        title: "Why the paper did not run ARC-LuGre: noisy velocity",
        look_at: "The error at 0.2 mm/s with the 0.5 µm encoder instead of the 20 nm laser, and ẑ.",
        question: "ARC-LuGre's friction model is driven by the measured velocity. At 0.2 mm/s a 0.5 µm encoder gives a velocity quantum of 2.5 mm/s. Does its advantage survive?",
        preset: "paper-low-speed-3",
        shared: &["sensor.resolution_m=5e-7"],
        slots: [ARC_LUGRE, DCARC],
        plots: &["error", "friction"],
        window_s: None,
        claim: Claim::NoAdvantage { figure: Figure::MaxError, factor: 1.5 },
        why: "The backward difference of a 0.5 µm encoder at 5 kHz moves in steps of q / Ts, more than ten times the speed of the run, so the observer's ẑ and the model's g(v) see quantisation noise; DCARC builds its model from the desired trajectory and does not care. With the 20 nm laser instead, ARC-LuGre's advantage returns.",
        counterfactual: Counterfactual {
            mechanism: "quantisation noise",
            change: "with the 20 nm laser instead of the encoder",
            shared: &["sensor.resolution_m=2e-8"],
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Opens { factor: 3.0 },
        },
    },
    Lesson {
        id: "low-speed-pid",
        title: "Where PID beats DCARC: starting through the bristle damping at 2 mm/s",
        look_at: "The error at each start and reversal, and the control input's parts: PID's I against DCARC's ua.",
        question: "At 2 mm/s, with the same feedback, which makes the smaller peak error: PID, or the paper's DCARC with its friction model?",
        preset: "paper-low-speed-2",
        shared: &[],
        slots: [PID, DCARC],
        plots: &["error", "control", "friction"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::MaxError, factor: 1.4 },
        why: "Below the damping velocity vd the rig's bristle damping σ₁ acts in full: every start and reversal pushes the carriage through a damper that DCARC's static model Âf Sf(v) + B̂ v does not hold, nor PID's. The feedback takes it up; PID's integral (its zero at k₁ / 4) takes the missing force over far faster than DCARC's D̂₀ (time constant kₛ / Γ₄), so PID's peak is the smaller. Let the damping fade at a quarter of the velocity (vd = vₛ / 4) and the gap closes, and DCARC's peak falls within the paper's 2 µm: this damping is why the simulated DCARC misses the paper's low-speed maximum (docs/paper-figures.md, exception 1).",
        counterfactual: Counterfactual {
            mechanism: "bristle damping",
            change: "with the bristle damping fading at a quarter of the velocity (vd = vₛ / 4)",
            shared: &[r#"rig.lugre.damping={"type":"velocity-dependent","vd_mps":0.00055}"#],
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Closes { factor: 1.3 },
        },
    },
    Lesson {
        id: "paper-low-speed-miss",
        title: "Why the simulated DCARC misses the paper at 0.2 mm/s",
        look_at: "The error at constant speed on the return stroke, D̂₀, and the figures against the paper's 0.2 µm bound.",
        question: "At 0.2 mm/s the simulated DCARC with the paper's gains misses the paper's bound at constant speed. B runs those gains; A the same with D̂₀'s adaptation rate Γ₄ ten times larger. Which holds the cruise better, and what does the paper's rig not have?",
        preset: "paper-low-speed-3",
        shared: &[],
        slots: [
            Slot { controller: "dcarc", sets: &["controller.gamma=[10,10,1,20000]"], label: "DCARC, Γ₄ × 10" },
            Slot { controller: "dcarc", sets: &[], label: "DCARC, the paper's Γ" },
        ],
        plots: &["error", "estimate", "friction"],
        window_s: None,
        claim: Claim::ASmallerBy { figure: Figure::ConstantSpeedError, factor: 3.0 },
        why: "At rest Âf Sf(ẏd) is zero and D̂₀ holds the loaded bristles. When the return stroke starts, D̂₀ must swing by the friction DCARC's static model does not hold (the bristles' holding force, the Stribeck excess, the Coulomb level's mismatch with Âf) at its slow rate (time constant kₛ / Γ₄), and the cruise figure counts from early in the cruise; ten times the rate swings it in time. Make the rig's friction what DCARC's model holds and the gap closes: the simulated rig's friction outside the static model, not the gains, is what makes DCARC miss the paper here (docs/paper-figures.md, exception 2).",
        counterfactual: Counterfactual {
            mechanism: "friction DCARC's static model does not hold",
            change: "with the rig's friction made DCARC's static model (stiff undamped bristles, no Stribeck excess, the Coulomb level of Âf)",
            shared: STATIC_FRICTION_RIG,
            sets: [&[], &[]],
            replace: [None, None],
            expect: Expect::Closes { factor: 1.1 },
        },
    },
];

/// The lesson with the given id.
///
/// # Errors
/// An unknown id; the error lists the lessons.
pub fn lesson(id: &str) -> Result<&'static Lesson> {
    LESSONS.iter().find(|l| l.id == id).ok_or_else(|| {
        let ids: Vec<&str> = LESSONS.iter().map(|l| l.id).collect();
        Error::unknown("lesson", id, &ids)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::teach::predict::prediction;
    use crate::teach::setup::setup;

    /// Code names a class must not read, and numbers in exponent form.
    fn code_names(text: &str) -> Vec<String> {
        let mut found: Vec<String> = ["m^", "Af^", "z^", "Gamma_", "_hat", "^2", "yd'", "e+0", "e-0"]
            .iter()
            .filter(|bad| text.contains(**bad))
            .map(|bad| bad.to_string())
            .collect();
        let chars: Vec<char> = text.chars().collect();
        for w in chars.windows(3) {
            if w[0].is_ascii_digit()
                && (w[1] == 'e' || w[1] == 'E')
                && (w[2].is_ascii_digit() || w[2] == '-' || w[2] == '+')
            {
                found.push(w.iter().collect());
            }
        }
        found
    }

    #[test]
    fn the_code_name_check_finds_what_it_looks_for() {
        assert_eq!(code_names("m^ against m̂"), ["m^"]);
        assert_eq!(code_names("a time constant of 3.49e9 s"), ["9e9"]);
        assert_eq!(code_names("Gamma_4"), ["Gamma_"]);
        assert!(code_names("m̂, Γ₄, ẑ, Âf Sf(ẏd), 3 ms, the encoder").is_empty());
    }

    #[test]
    fn every_text_of_every_lesson_has_its_symbols_typeset_and_no_exponent() {
        let summary = crate::teach::summary::summary().unwrap();
        for l in LESSONS {
            let p = prediction(l);
            let s = setup(l).unwrap();
            let row = summary.rows.iter().find(|r| r.id == l.id).unwrap();
            let (v, _) = crate::teach::lessons::run(l).unwrap();
            let mut texts = vec![
                l.title.to_string(),
                l.look_at.to_string(),
                l.question.to_string(),
                l.why.to_string(),
                l.counterfactual.mechanism.to_string(),
                l.counterfactual.change.to_string(),
                p.question,
                v.claim,
                v.explanation,
                row.counterfactual.clone(),
                s.reference,
                s.sensor,
            ];
            texts.extend(p.choices.into_iter().map(|c| c.text));
            texts.extend(s.rig);
            texts.extend(s.slots);
            texts.extend(l.slots.iter().map(|x| x.label.to_string()));
            for t in &texts {
                assert!(code_names(t).is_empty(), "{}: {:?} in {t}", l.id, code_names(t));
            }
        }
        for line in summary.lines() {
            assert!(code_names(&line).is_empty(), "{line}");
        }
    }
}
