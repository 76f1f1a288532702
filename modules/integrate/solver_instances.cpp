// SPDX-License-Identifier: MIT
// The solver's one instantiation for D = 2 and 3 (integrate.cppm declares them extern).
module rime.integrate;

template class rime::Solver<2>;
template class rime::Solver<3>;
