// Wide line segments as plain triangles: two per segment, widened in the vertex shader to a
// constant width in pixels. three.js's own wide lines draw one instance per segment, and
// software WebGL (SwiftShader, headless Chromium) sets up every instance as a draw of its own:
// on an octree mesh's 40k singular edges that was seconds of the first frame.
import * as THREE from 'three';

const vertexShader = /* glsl */ `
#include <common>
#include <clipping_planes_pars_vertex>
uniform float linewidth;
uniform vec2 resolution;
attribute vec3 other;
attribute float side;
varying vec3 vColor;
void main() {
  vec4 here = modelViewMatrix * vec4(position, 1.0);
  vec4 there = modelViewMatrix * vec4(other, 1.0);
  // An end behind the near plane would flip the direction on screen: bring it onto the plane.
  float nearZ = -0.5 * projectionMatrix[3][2] / projectionMatrix[2][2];
  if (here.z > nearZ && there.z < nearZ) here.xyz = mix(here.xyz, there.xyz, (here.z - nearZ) / (here.z - there.z));
  vec4 mvPosition = here;
  vec4 clip = projectionMatrix * here;
  vec4 clipThere = projectionMatrix * there;
  vec2 dir = clipThere.xy / clipThere.w * resolution - clip.xy / clip.w * resolution;
  dir = dot(dir, dir) > 1e-12 ? normalize(dir) : vec2(1.0, 0.0);
  // Half the width on each side, in clip units (2 / resolution per pixel).
  clip.xy += vec2(-dir.y, dir.x) * side * linewidth / resolution * clip.w;
  gl_Position = clip;
#ifdef USE_COLOR
  vColor = color;
#else
  vColor = vec3(1.0);
#endif
#include <clipping_planes_vertex>
}`;

const fragmentShader = /* glsl */ `
#include <common>
#include <clipping_planes_pars_fragment>
uniform vec3 diffuse;
uniform float opacity;
varying vec3 vColor;
void main() {
#include <clipping_planes_fragment>
  gl_FragColor = vec4(diffuse * vColor, opacity);
#include <tonemapping_fragment>
#include <colorspace_fragment>
}`;

// The material: `linewidth` in pixels and `resolution` (the view's size in CSS pixels) as on
// three.js's LineMaterial, so the scene sets them the same way.
export class FatLineMaterial extends THREE.ShaderMaterial {
  constructor({ linewidth = 3, color = 0xffffff, vertexColors = false, clippingPlanes = [] } = {}) {
    super({
      uniforms: { linewidth: { value: linewidth }, resolution: { value: new THREE.Vector2(1, 1) },
        diffuse: { value: new THREE.Color(color) }, opacity: { value: 1 } },
      vertexShader, fragmentShader, clipping: true, vertexColors, clippingPlanes,
      side: THREE.DoubleSide,  // a segment's two triangles face the camera or away, by its direction
    });
  }
  get linewidth() { return this.uniforms.linewidth.value; }
  // (ShaderMaterial's constructor sets a linewidth of its own before the uniforms exist.)
  set linewidth(w) { if (this.uniforms.linewidth) this.uniforms.linewidth.value = w; }
  get resolution() { return this.uniforms.resolution.value; }
}

// Segments (6 floats each: two end points) with optional per-end colours (6 floats each) as one
// mesh of 4 vertices and 2 triangles per segment; `userData.segments` is their count.
export function fatLineMesh(pos, col, material) {
  const n = pos.length / 6;
  const here = new Float32Array(12 * n), other = new Float32Array(12 * n), side = new Float32Array(4 * n);
  const colour = col ? new Float32Array(12 * n) : null;
  const index = new (4 * n > 65535 ? Uint32Array : Uint16Array)(6 * n);
  // Per segment: vertices start (+, -), end (-, +); both sides of the end see the direction
  // reversed. Triangles (0, 1, 2) and (1, 3, 2).
  for (let s = 0; s < n; ++s) {
    const p = 6 * s, v = 12 * s;
    for (let c = 0; c < 3; ++c) {
      const a = pos[p + c], b = pos[p + 3 + c];
      here[v + c] = a, here[v + 3 + c] = a, here[v + 6 + c] = b, here[v + 9 + c] = b;
      other[v + c] = b, other[v + 3 + c] = b, other[v + 6 + c] = a, other[v + 9 + c] = a;
      if (colour) {
        const ca = col[p + c], cb = col[p + 3 + c];
        colour[v + c] = ca, colour[v + 3 + c] = ca, colour[v + 6 + c] = cb, colour[v + 9 + c] = cb;
      }
    }
    side[4 * s] = 1, side[4 * s + 1] = -1, side[4 * s + 2] = -1, side[4 * s + 3] = 1;
    const q = 4 * s, i = 6 * s;
    index[i] = q, index[i + 1] = q + 1, index[i + 2] = q + 2;
    index[i + 3] = q + 1, index[i + 4] = q + 3, index[i + 5] = q + 2;
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(here, 3));
  g.setAttribute('other', new THREE.BufferAttribute(other, 3));
  g.setAttribute('side', new THREE.BufferAttribute(side, 1));
  if (colour) g.setAttribute('color', new THREE.BufferAttribute(colour, 3));
  g.setIndex(new THREE.BufferAttribute(index, 1));
  const mesh = new THREE.Mesh(g, material);
  mesh.userData.segments = n;
  mesh.raycast = () => {};  // lines are never picked
  return mesh;
}
