// XmlGridWriter.cxx — see the header.
#include "XmlGridWriter.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace ruppert_mesh
{

vtkStandardNewMacro(Base64Stream);
vtkStandardNewMacro(XmlGridWriter);

namespace
{

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr std::size_t kBufferCharacters = 49152; // a multiple of 4

// Every 12 bits as their two characters (the high six bits' first): 8 KB,
// so that three bytes take two look-ups instead of four.
struct CharacterPairs
{
  char pair[4096][2];
  CharacterPairs()
  {
    for (int bits = 0; bits < 4096; ++bits)
    {
      pair[bits][0] = kAlphabet[bits >> 6];
      pair[bits][1] = kAlphabet[bits & 0x3f];
    }
  }
};
const CharacterPairs kPairs;

// Three bytes as four characters (six bits each, high bits first).
inline void encodeTriplet(unsigned char a, unsigned char b, unsigned char c, char* out)
{
  const unsigned bits = (unsigned(a) << 16) | (unsigned(b) << 8) | unsigned(c);
  std::memcpy(out, kPairs.pair[bits >> 12], 2);
  std::memcpy(out + 2, kPairs.pair[bits & 0xfff], 2);
}

// The smallest and largest of `count` values `stride` apart, NaN skipped:
// a comparison with NaN is false, so a NaN never replaces lo or hi (which
// start at the extreme doubles). Integers are compared as themselves and
// converted once (exact for every type written here but 64-bit ids past
// 2^53, which VTK converts the same way).
template <typename T>
void valueRange(const T* values, vtkIdType count, int stride, double range[2])
{
  if (std::is_integral<T>::value)
  {
    T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
    for (vtkIdType i = 0; i < count; ++i)
    {
      const T v = values[i * stride];
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
    range[0] = count > 0 ? static_cast<double>(lo) : VTK_DOUBLE_MAX;
    range[1] = count > 0 ? static_cast<double>(hi) : VTK_DOUBLE_MIN;
    return;
  }
  double lo = VTK_DOUBLE_MAX, hi = VTK_DOUBLE_MIN;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(values[i * stride]);
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  range[0] = lo;
  range[1] = hi;
}

// Per-component ranges and, for several components, the range of the
// Euclidean norm (its square's range, then square roots), NaN skipped.
template <typename T>
void cacheTypedRanges(vtkAOSDataArrayTemplate<T>* array)
{
  const int components = array->GetNumberOfComponents();
  const vtkIdType tuples = array->GetNumberOfTuples();
  const T* values = array->GetPointer(0);
  std::vector<double> ranges(2 * static_cast<std::size_t>(components));
  for (int c = 0; c < components; ++c)
  {
    valueRange(values + c, tuples, components, &ranges[2 * c]);
  }
  double norm[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (vtkIdType t = 0; components > 1 && t < tuples; ++t)
  {
    double squared = 0.0;
    for (int c = 0; c < components; ++c)
    {
      const double v = static_cast<double>(values[t * components + c]);
      squared += v * v;
    }
    norm[0] = squared < norm[0] ? squared : norm[0];
    norm[1] = squared > norm[1] ? squared : norm[1];
  }
  vtkInformation* info = array->GetInformation();
  vtkNew<vtkInformationVector> perComponent;
  perComponent->SetNumberOfInformationObjects(components);
  for (int c = 0; c < components; ++c)
  {
    perComponent->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), &ranges[2 * c], 2);
  }
  info->Set(vtkAbstractArray::PER_COMPONENT(), perComponent);
  if (components > 1 && norm[0] <= norm[1])
  {
    const double range[2] = { std::sqrt(norm[0]), std::sqrt(norm[1]) };
    info->Set(vtkDataArray::L2_NORM_RANGE(), range, 2);
  }
}

void cacheArrayRange(vtkDataArray* array)
{
  if (!array || array->GetNumberOfTuples() == 0)
  {
    return;
  }
  if (auto* d = vtkAOSDataArrayTemplate<double>::FastDownCast(array))
  {
    cacheTypedRanges(d);
  }
  else if (auto* f = vtkAOSDataArrayTemplate<float>::FastDownCast(array))
  {
    cacheTypedRanges(f);
  }
  else if (auto* i = vtkAOSDataArrayTemplate<int>::FastDownCast(array))
  {
    cacheTypedRanges(i);
  }
  else if (auto* l = vtkAOSDataArrayTemplate<long long>::FastDownCast(array))
  {
    cacheTypedRanges(l);
  }
  else if (auto* u = vtkAOSDataArrayTemplate<unsigned char>::FastDownCast(array))
  {
    cacheTypedRanges(u);
  }
}

} // namespace

void cacheRanges(vtkUnstructuredGrid* grid)
{
  for (vtkDataSetAttributes* attributes :
    { static_cast<vtkDataSetAttributes*>(grid->GetPointData()), static_cast<vtkDataSetAttributes*>(grid->GetCellData()) })
  {
    for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
    {
      cacheArrayRange(attributes->GetArray(a));
    }
  }
  if (grid->GetPoints())
  {
    cacheArrayRange(grid->GetPoints()->GetData());
  }
  if (grid->GetCells())
  {
    cacheArrayRange(grid->GetCells()->GetConnectivityArray());
  }
  cacheArrayRange(grid->GetCellTypesArray());
}

Base64Stream::Base64Stream()
{
  this->Encoded.reserve(kBufferCharacters);
}

bool Base64Stream::flush()
{
  if (!this->Encoded.empty())
  {
    this->Stream->write(this->Encoded.data(), static_cast<std::streamsize>(this->Encoded.size()));
    this->Encoded.clear();
  }
  return !this->Stream->fail();
}

int Base64Stream::StartWriting()
{
  if (!this->Superclass::StartWriting())
  {
    return 0;
  }
  this->PendingCount = 0;
  this->Encoded.clear();
  return 1;
}

int Base64Stream::Write(void const* data, std::size_t length)
{
  const unsigned char* in = static_cast<const unsigned char*>(data);
  const unsigned char* end = in + length;
  // Complete a triplet left over from the last call.
  while (this->PendingCount > 0 && this->PendingCount < 3 && in != end)
  {
    if (this->PendingCount == 2)
    {
      char out[4];
      encodeTriplet(this->Pending[0], this->Pending[1], *in++, out);
      this->Encoded.insert(this->Encoded.end(), out, out + 4);
      this->PendingCount = 0;
      break;
    }
    this->Pending[this->PendingCount++] = *in++;
  }
  while (end - in >= 3)
  {
    if (this->Encoded.size() + 4 > kBufferCharacters && !this->flush())
    {
      return 0;
    }
    const std::size_t triplets =
      std::min(static_cast<std::size_t>(end - in) / 3, (kBufferCharacters - this->Encoded.size()) / 4);
    const std::size_t at = this->Encoded.size();
    this->Encoded.resize(at + 4 * triplets);
    char* out = this->Encoded.data() + at;
    for (std::size_t t = 0; t < triplets; ++t, in += 3, out += 4)
    {
      encodeTriplet(in[0], in[1], in[2], out);
    }
  }
  while (in != end)
  {
    this->Pending[this->PendingCount++] = *in++;
  }
  return 1;
}

int Base64Stream::EndWriting()
{
  if (this->PendingCount > 0)
  {
    // One byte left: two characters and "=="; two bytes: three and "=".
    char out[4];
    encodeTriplet(this->Pending[0], this->PendingCount == 2 ? this->Pending[1] : 0, 0, out);
    out[3] = '=';
    if (this->PendingCount == 1)
    {
      out[2] = '=';
    }
    this->Encoded.insert(this->Encoded.end(), out, out + 4);
    this->PendingCount = 0;
  }
  return this->flush() ? 1 : 0;
}

XmlGridWriter::XmlGridWriter()
{
  vtkNew<Base64Stream> encoder;
  this->SetDataStream(encoder);
}

void XmlGridWriter::WriteArrayInline(
  vtkAbstractArray* a, vtkIndent indent, const char* alternateName, int writeNumTuples)
{
  vtkDataArray* data = vtkDataArray::SafeDownCast(a);
  if (data && !data->GetInformation()->Has(vtkAbstractArray::PER_COMPONENT()))
  {
    cacheArrayRange(data);
  }
  this->Superclass::WriteArrayInline(a, indent, alternateName, writeNumTuples);
}

} // namespace ruppert_mesh
