// SPDX-License-Identifier: MIT
// rime: the umbrella module; it only re-exports.
export module rime;
export import rime.math;
export import rime.kernel;
export import rime.geometry;
export import rime.materials;
export import rime.particles;
export import rime.neighbours;
export import rime.fluid;
export import rime.thermal;
export import rime.integrate;
export import rime.scene;
export import rime.observe;
export import rime.stepper;
export import rime.cases;
export import rime.io;
