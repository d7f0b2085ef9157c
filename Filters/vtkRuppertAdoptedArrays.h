// vtkRuppertAdoptedArrays — the engine's output vectors as VTK arrays,
// without a copy.
//
// vtkAOSDataArrayTemplate::SetArray takes a buffer it did not allocate, with
// a free function to release it later; that function is a plain function
// pointer, called with the buffer's address only. So the std::vector whose
// buffer a VTK array takes over is moved (a move keeps the buffer where it
// is) into a table keyed by that address, and the free function erases it
// from the table, which frees the buffer. VTK calls it once, whichever way
// the array goes: deleted, shallow copies and all, or resized (VTK then
// copies into memory of its own first). A private header of the
// RuppertMesh::RuppertMeshFilters module (not installed, not wrapped).
#pragma once

#include "vtkAbstractArray.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace vtkRuppertAdoptedArrays
{

// A vector kept alive while VTK uses its buffer.
struct Held
{
  virtual ~Held() = default;
};

template <typename T>
struct HeldVector : Held
{
  explicit HeldVector(std::vector<T>&& moved)
    : values(std::move(moved))
  {
  }
  std::vector<T> values;
};

// Keeps `held` until VTK frees `address`; the free function to give VTK.
using FreeFunction = void (*)(void*);
FreeFunction keep(const void* address, std::unique_ptr<Held> held);

// `array` takes `values`'s buffer as its tuples of `components` values and
// `values` is left empty. T and the array's value type must have the same
// size and representation (uint32 ids in a vtkTypeInt32Array below 2^31, an
// 8-bit enum in a vtkUnsignedCharArray).
template <typename Array, typename T>
void adopt(std::vector<T>& values, Array* array, int components = 1)
{
  using Value = typename Array::ValueType;
  static_assert(sizeof(Value) == sizeof(T), "the array's values must have the vector's width");
  array->SetNumberOfComponents(components);
  const std::size_t size = values.size();
  if (size == 0)
  {
    array->SetNumberOfTuples(0);
    values = std::vector<T>();
    return;
  }
  auto held = std::make_unique<HeldVector<T>>(std::move(values));
  Value* buffer = reinterpret_cast<Value*>(held->values.data());
  const FreeFunction release = keep(buffer, std::move(held));
  array->SetArray(buffer, static_cast<vtkIdType>(size), 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(release);
  values = std::vector<T>();
}

} // namespace vtkRuppertAdoptedArrays
