// SPDX-License-Identifier: MIT
// The solver's one instantiation for D = 2 (integrate.cppm declares it extern); D = 3 has a file of its
// own so that the two, the longest compiles of the build, run in parallel.
module rime.integrate;

template class rime::Solver<2>;
