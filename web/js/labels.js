// Human names for what the bindings identify by key. The physics' own numbers
// (defaults, ranges, units) come from the wasm schemas; only wording lives here.

export const CONTROLLERS = {
  pid: { short: "PID", long: "PID", help: "Classical PID on the tracking error, as industry uses." },
  "pid-ff": {
    short: "PID+FF",
    long: "PID + feed-forward",
    help: "PID plus a fixed feed-forward from the nominal model: m0, B0, Af0 are DCARC's initial estimates θ̂(0), not the rig's true values (Feed-forward gains below).",
  },
  dcarc: {
    short: "DCARC",
    long: "DCARC (adaptive robust)",
    help: "Desired-compensation ARC (eq. 14-16): model compensation from the desired trajectory, adapted by projection, plus robust feedback on p = e' + k1 e.",
  },
  "arc-lugre": {
    short: "ARC-LuGre",
    long: "ARC + LuGre observer",
    help: "ARC with LuGre friction compensation and a projection-type friction-state observer ẑ (eq. 20-24).",
  },
  drc: { short: "DRC", long: "DRC (robust only)", help: "The robust feedback of DCARC with adaptation off." },
  ac: { short: "AC", long: "AC (adaptive only)", help: "Adaptation without the robust term: fragile to disturbances." },
  steps: {
    short: "Steps",
    long: "Open-loop input steps (Fig. 2)",
    help: "No feedback: the input rises in small held steps, then falls (the paper's Fig. 2). Below break-away each step settles at about u/σ0 (presliding). Pick the trajectory “Hold at rest” and the 20 nm laser to watch it.",
  },
};

export const controllerShort = (type) => CONTROLLERS[type]?.short ?? type;
export const controllerLong = (type) => CONTROLLERS[type]?.long ?? type;

// The effects' names; their physics (the help under each name) comes from the core,
// `effectExplanation`, the same sentences the identification uses.
export const EFFECTS = {
  lugre: { name: "LuGre dynamic friction" },
  viscous: { name: "Viscous friction" },
  coulomb: { name: "Coulomb friction" },
  stribeck: { name: "Stribeck effect" },
  asymmetry: { name: "Direction asymmetry" },
  "viscous-asymmetry": { name: "Direction asymmetry, viscous" },
  spring: { name: "Cable carrier spring" },
  "position-friction": { name: "Friction on a stretch" },
  cogging: { name: "Cogging" },
  ripple: { name: "Force ripple" },
  offset: { name: "Constant offset force" },
  payload: { name: "Payload change" },
  disturbance: { name: "External disturbance" },
  vibration: { name: "Carriage vibration" },
};

// Order of the rig panel: the paper's rig first, then the effects one adds in class.
export const EFFECT_ORDER = [
  "lugre",
  "stribeck",
  "coulomb",
  "viscous",
  "asymmetry",
  "viscous-asymmetry",
  "spring",
  "position-friction",
  "cogging",
  "ripple",
  "offset",
  "payload",
  "disturbance",
  "vibration",
];

export const PRESETS = {
  "paper-high-speed": "Paper · high speed (0.4 m at 2 m/s)",
  "paper-low-speed-1": "Paper · low speed 1 (0.1 m at 20 mm/s)",
  "paper-low-speed-2": "Paper · low speed 2 (10 mm at 2 mm/s)",
  "paper-low-speed-3": "Paper · low speed 3 (1 mm at 0.2 mm/s)",
  "paper-low-speed-3-avg4": "Paper · low speed 3, 4-point velocity",
  excitation: "Persistent excitation (sine 0.2 m at 1.5 Hz, raised Γ)",
};

export const CUSTOM_TRAJECTORIES = {
  "custom-trapezoid": { type: "trapezoid", label: "Custom trapezoid" },
  "custom-s-curve": { type: "s-curve", label: "Custom S-curve (jerk-limited)" },
  "custom-sine": { type: "sine", label: "Custom sine" },
  "custom-hold": { type: "hold", label: "Hold at rest (for open-loop steps)" },
};

// The projection's bounds are rarely changed in class: shown folded.
export const PROJECTION_GROUP = "Projection bounds";

// Groups of gains by key prefix, so long gain lists read as the paper's structure.
export function gainGroup(key) {
  if (key.startsWith("gamma.") || ["gamma_d", "gamma_z", "velocity_cutoff_hz"].includes(key))
    return "Adaptation and observer";
  if (key.startsWith("theta0.") || key === "d0_initial_v") return "Initial estimates θ̂(0)";
  if (key.startsWith("theta_m") || key === "d0_min_v" || key === "d0_max_v") return PROJECTION_GROUP;
  if (key.startsWith("lugre.") || key === "mass_v_s2_per_m") return "Model the controller assumes";
  if (key.startsWith("shape.")) return "Sign shape Sf";
  if (key.startsWith("ff_")) return "Feed-forward";
  if (["step_v", "steps", "hold_s", "delay_s"].includes(key)) return "Input staircase";
  return "Feedback";
}
