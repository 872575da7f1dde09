// Colours shared by the 3D view, the matrix and the legends.
import { Color } from 'three';

// Well-separated hues for ids (golden-angle steps), mid lightness so they read on white.
export function idColor(id) {
  const hue = (id * 137.508) % 360;
  const light = 0.45 + 0.1 * ((id >> 1) % 2);
  return new Color().setHSL(hue / 360, 0.65, light);
}

export function cssColor(c) {
  return `#${c.getHexString()}`;
}

// Singular curves by valence: boundary valence 1 and 3, interior 3 and 5, then 4, 6, 7 and 8
// each its own (the legend lists every valence, so two valences must not share a colour; octree
// meshes have 7 and 8), valences past 8 one colour.
const VALENCE = {
  1: '#1f77b4', 2: '#7f7f7f', 3: '#2ca02c', 4: '#17becf', 5: '#d62728', 6: '#9467bd', 7: '#8c564b', 8: '#e377c2',
};
const OTHER_VALENCE = '#bcbd22';
export function valenceColor(valence) {
  return new Color(valenceCss(valence));
}
export function valenceCss(valence) {
  return VALENCE[valence] || OTHER_VALENCE;
}

// Matrix entries: hue by relation kind, saturation by strength (as in matrix.svg).
export function relationCss(kind, strength) {
  const hue = kind === 'adjacent' ? 215 : kind === 'intersecting' ? 125 : 0;
  return `hsl(${hue}, ${(35 + 65 * strength).toFixed(0)}%, 45%)`;
}

export const HIGHLIGHT = new Color('#ffb000');
export const BOUNDARY = new Color('#c9ced6');
export const LINK = new Color('#222831');
export const CORNER = new Color('#111111');
export const CHECK = new Color('#e0115f');
