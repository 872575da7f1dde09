// The GLSL both screen-space materials (fat_lines.js, round_dots.js) share: they widen their
// triangles in clip space by a size in pixels, take the per-vertex colour when there is one, and
// honour the view's clipping plane.

// Declarations at the top of the vertex shader (before the material's own).
export const vertexHead = /* glsl */ `
#include <common>
#include <clipping_planes_pars_vertex>
uniform vec2 resolution;
varying vec3 vColor;
`;

// Statements ending the vertex shader's main(), after gl_Position is set from mvPosition's clip
// position (clipping reads mvPosition).
export const vertexTail = /* glsl */ `
#ifdef USE_COLOR
  vColor = color;
#else
  vColor = vec3(1.0);
#endif
#include <clipping_planes_vertex>
`;

// Declarations at the top of the fragment shader.
export const fragmentHead = /* glsl */ `
#include <common>
#include <clipping_planes_pars_fragment>
uniform vec3 diffuse;
varying vec3 vColor;
`;

// Statements ending the fragment shader's main().
export const fragmentTail = /* glsl */ `
#include <tonemapping_fragment>
#include <colorspace_fragment>
`;
