// Human names for what the bindings identify by key. The physics' own numbers
// (defaults, ranges, units) come from the wasm schemas; only wording lives here.

export const CONTROLLERS = {
  pid: { short: "PID", long: "PID", help: "Classical PID on the tracking error, as industry uses." },
  "pid-ff": {
    short: "PID+FF",
    long: "PID + feed-forward",
    help: "PID plus a fixed feed-forward from the nominal mass and friction.",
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
};

export const controllerShort = (type) => CONTROLLERS[type]?.short ?? type;
export const controllerLong = (type) => CONTROLLERS[type]?.long ?? type;

export const EFFECTS = {
  lugre: {
    name: "LuGre dynamic friction",
    help: "Elastic bristles: presliding spring motion and friction that lags velocity. Replaces Coulomb + Stribeck + viscous.",
  },
  viscous: { name: "Viscous friction", help: "A force proportional to velocity." },
  coulomb: { name: "Coulomb friction", help: "A constant force opposing the motion (static model, eq. 5)." },
  stribeck: { name: "Stribeck effect", help: "Extra friction near zero velocity (stiction) on top of Coulomb." },
  asymmetry: { name: "Direction asymmetry", help: "The Coulomb level differs between +x and −x motion." },
  cogging: { name: "Cogging", help: "Attraction of the iron core to the magnets, periodic in position." },
  ripple: { name: "Force ripple", help: "The force per volt varies with position: an error proportional to u." },
  offset: { name: "Constant offset force", help: "Gravity on an inclined axis, or a cable carrier's pull." },
  payload: { name: "Payload change", help: "The moving mass changes at a given time." },
  disturbance: { name: "External disturbance", help: "A step, a sine and band-limited noise." },
  vibration: { name: "Carriage vibration", help: "Amplifier current noise shakes the carriage about 1 µm at rest." },
};

// Order of the rig panel: the paper's rig first, then the effects one adds in class.
export const EFFECT_ORDER = [
  "lugre",
  "stribeck",
  "coulomb",
  "viscous",
  "asymmetry",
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
};

export const CUSTOM_TRAJECTORIES = {
  "custom-trapezoid": { type: "trapezoid", label: "Custom trapezoid" },
  "custom-s-curve": { type: "s-curve", label: "Custom S-curve (jerk-limited)" },
  "custom-sine": { type: "sine", label: "Custom sine" },
};

// Groups of gains by key prefix, so long gain lists read as the paper's structure.
export function gainGroup(key) {
  if (key.startsWith("gamma.") || ["gamma_d", "gamma_z", "velocity_cutoff_hz"].includes(key))
    return "Adaptation and observer";
  if (key.startsWith("theta0.")) return "Initial estimates θ̂(0)";
  if (key.startsWith("lugre.") || key === "mass_v_s2_per_m") return "Model the controller assumes";
  if (key.startsWith("shape.")) return "Sign shape Sf";
  if (key.startsWith("ff_")) return "Feed-forward";
  return "Feedback";
}
