// NumpyArrays.h — the array types the module ruppertmesh._core takes and
// the one way it hands a vector back to numpy (no copy).
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

namespace ruppert
{
namespace python
{
namespace nb = nanobind;

using PointArray = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using PairArray = nb::ndarray<const std::uint32_t, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using TripleArray = nb::ndarray<const std::uint32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using RegionArray = nb::ndarray<const double, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;
using ValueArray = nb::ndarray<const double, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
using IndexArray = nb::ndarray<const std::uint32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
using MarkerArray = nb::ndarray<const std::int64_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
using TableArray = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

// A numpy array of the given shape owning `values` (moved, not copied).
template <typename T>
nb::ndarray<nb::numpy, T> toNumpy(std::vector<T>&& values, std::initializer_list<std::size_t> shape)
{
  auto* owned = new std::vector<T>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(owned->data(), shape, owner);
}

// Registers triangle_output and delaunay_triangles (TriangleBinding.cxx).
void defineTriangleFunctions(nb::module_& m);

} // namespace python
} // namespace ruppert
