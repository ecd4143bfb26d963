// Viridis (van der Walt and Smith 2015, matplotlib's default map): perceptually uniform and
// readable in grey, sampled at 9 stops and interpolated linearly.
const STOPS = [
  [0.267, 0.005, 0.329], [0.279, 0.175, 0.483], [0.230, 0.322, 0.546], [0.173, 0.449, 0.558],
  [0.128, 0.567, 0.551], [0.153, 0.680, 0.504], [0.360, 0.785, 0.388], [0.668, 0.862, 0.196],
  [0.993, 0.906, 0.144],
];

export function viridis(t, out, at) {
  t = Math.max(0, Math.min(1, Number.isFinite(t) ? t : 0)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(t));
  const f = t - i, a = STOPS[i], b = STOPS[i + 1];
  out[at] = a[0] + f * (b[0] - a[0]);
  out[at + 1] = a[1] + f * (b[1] - a[1]);
  out[at + 2] = a[2] + f * (b[2] - a[2]);
}

export function cssViridis(t) {
  const c = [0, 0, 0];
  viridis(t, c, 0);
  return `rgb(${c.map((x) => Math.round(255 * x)).join(',')})`;
}

// Two phases: water blue, the other (oil or air) amber; walls grey; buffers a lighter grey.
export const PHASE_COLOURS = [[0.16, 0.45, 0.85], [0.93, 0.62, 0.12]];
export const WALL_COLOUR = [0.55, 0.55, 0.55];
export const BUFFER_COLOUR = [0.78, 0.78, 0.78];
