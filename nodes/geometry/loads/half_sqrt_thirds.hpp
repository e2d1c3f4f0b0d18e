// t_i <- (0.5 sqrt(t_i)) / 3 over an array (a face's third of its area from |n|^2, n the
// face's normal (b - a) x (c - a)): the middle pass of surface_tributary_areas (load_model.cpp),
// in the widest vectors the CPU has. IEEE sqrt, product and quotient are correctly rounded in
// every width, so each lane is the scalar expression's bits whatever the CPU.
#pragma once

#include <cstddef>

namespace vaultgraph::geometry {

/// The vector widths (doubles an instruction) of the kernels; `widest`: the CPU's widest.
enum class SimdWidth { widest = 0, sse2 = 2, avx = 4, avx512 = 8 };

/// Whether this CPU (and its operating system) runs the kernel of `width`.
bool simd_width_supported(SimdWidth width);

/// t_i <- (0.5 sqrt(t_i)) / 3 for i < n, with the kernel of `width` (which must be supported).
void half_sqrt_thirds(double* t, std::size_t n, SimdWidth width = SimdWidth::widest);

}  // namespace vaultgraph::geometry
