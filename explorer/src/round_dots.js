// Round dots of a constant size in pixels as two triangles each, widened in the vertex shader.
// Point sprites with a disc texture cost software WebGL (SwiftShader) about a second per frame
// for an octree mesh's 23k singular vertices; these quads draw in a small part of that.
import * as THREE from 'three';

const vertexShader = /* glsl */ `
#include <common>
#include <clipping_planes_pars_vertex>
uniform float size;
uniform vec2 resolution;
attribute vec2 corner;
varying vec3 vColor;
varying vec2 vCorner;
void main() {
  vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
  vec4 clip = projectionMatrix * mvPosition;
  // Half the size each way, in clip units (2 / resolution per pixel).
  clip.xy += corner * size / resolution * clip.w;
  gl_Position = clip;
  vCorner = corner;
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
varying vec3 vColor;
varying vec2 vCorner;
void main() {
#include <clipping_planes_fragment>
  if (dot(vCorner, vCorner) > 1.0) discard;
  gl_FragColor = vec4(diffuse * vColor, 1.0);
#include <tonemapping_fragment>
#include <colorspace_fragment>
}`;

// `size` in pixels as on PointsMaterial; the view's size is read from the renderer at each draw.
export class DotMaterial extends THREE.ShaderMaterial {
  constructor({ size = 4, color = 0xffffff, clippingPlanes = [] } = {}) {
    super({
      uniforms: { size: { value: size }, resolution: { value: new THREE.Vector2(1, 1) },
        diffuse: { value: new THREE.Color(color) } },
      vertexShader, fragmentShader, clipping: true, vertexColors: true, clippingPlanes,
      side: THREE.DoubleSide,
    });
  }
  get size() { return this.uniforms.size.value; }
  set size(s) { if (this.uniforms.size) this.uniforms.size.value = s; }
}

// Dots at `pos` (3 floats each), 4 vertices each: dot i's colour is that of vertices 4i to 4i + 3
// (white at first, times the material's colour). `userData.dots` is their count.
export function dotMesh(pos, material) {
  const n = pos.length / 3;
  const at = new Float32Array(12 * n), corner = new Float32Array(8 * n);
  const index = new (4 * n > 65535 ? Uint32Array : Uint16Array)(6 * n);
  const square = [-1, -1, 1, -1, -1, 1, 1, 1];
  for (let i = 0; i < n; ++i) {
    for (let k = 0; k < 4; ++k) {
      for (let c = 0; c < 3; ++c) at[12 * i + 3 * k + c] = pos[3 * i + c];
      corner[8 * i + 2 * k] = square[2 * k];
      corner[8 * i + 2 * k + 1] = square[2 * k + 1];
    }
    const v = 4 * i, j = 6 * i;  // triangles (0, 1, 2) and (1, 3, 2) of the dot's square
    index[j] = v, index[j + 1] = v + 1, index[j + 2] = v + 2;
    index[j + 3] = v + 1, index[j + 4] = v + 3, index[j + 5] = v + 2;
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(at, 3));
  g.setAttribute('corner', new THREE.BufferAttribute(corner, 2));
  g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(12 * n).fill(1), 3));
  g.setIndex(new THREE.BufferAttribute(index, 1));
  const mesh = new THREE.Mesh(g, material);
  mesh.userData.dots = n;
  mesh.raycast = () => {};  // dots are never picked
  const view = new THREE.Vector2();
  mesh.onBeforeRender = (renderer) => material.uniforms.resolution.value.copy(renderer.getSize(view));
  return mesh;
}
