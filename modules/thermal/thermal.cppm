// SPDX-License-Identifier: MIT
// rime.thermal: heat conduction, enthalpy-based freezing and the ice conductivity correction.
export module rime.thermal;
export import :fields;
export import :conduction;
export import :phase;
export import :reference;
export import :implicit;
