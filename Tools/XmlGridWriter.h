// XmlGridWriter — ruppert-mesh's .vtu writer: VTK's
// vtkXMLUnstructuredGridWriter with a faster base64 encoder.
//
// The tool writes inline base64 ("binary" data mode; raw appended data
// cannot be read by ParaView 5.11 with Debian 12's expat). VTK 9.2's
// vtkBase64OutputStream encodes three bytes at a time and hands each four
// characters to the ostream, a call per four characters: a third of the time
// of writing a large mesh. Base64Stream encodes the same characters (RFC 4648,
// '=' padding, no line breaks) into a 48 KB buffer and writes it whole.
#pragma once

#include "vtkOutputStream.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstddef>
#include <vector>

class vtkUnstructuredGrid;

namespace ruppert_mesh
{

class Base64Stream : public vtkOutputStream
{
public:
  static Base64Stream* New();
  vtkTypeMacro(Base64Stream, vtkOutputStream);
  int StartWriting() override;
  int Write(void const* data, std::size_t length) override;
  int EndWriting() override;

protected:
  Base64Stream();
  ~Base64Stream() override = default;

private:
  Base64Stream(const Base64Stream&) = delete;
  void operator=(const Base64Stream&) = delete;
  bool flush();

  unsigned char Pending[2] = { 0, 0 }; // bytes of an unfinished triplet
  std::size_t PendingCount = 0;
  std::vector<char> Encoded; // characters not yet written
};

class XmlGridWriter : public vtkXMLUnstructuredGridWriter
{
public:
  static XmlGridWriter* New();
  vtkTypeMacro(XmlGridWriter, vtkXMLUnstructuredGridWriter);

protected:
  XmlGridWriter();
  ~XmlGridWriter() override = default;
  // Every array's RangeMin/RangeMax cached first, as cacheRanges does (when
  // the array has none cached): also those of the arrays VTK makes while
  // writing, the cells' connectivity and offsets, whose ranges VTK 9.2 would
  // compute through vtkSMPTools at about 200 instructions a value.
  void WriteArrayInline(vtkAbstractArray* a, vtkIndent indent, const char* alternateName = nullptr,
    int writeNumTuples = 0) override;

private:
  XmlGridWriter(const XmlGridWriter&) = delete;
  void operator=(const XmlGridWriter&) = delete;
};

// The value ranges the XML writer writes (RangeMin, RangeMax) of the
// grid's point and cell arrays, points and connectivity, computed in one
// typed pass each and cached in the arrays' information, where
// vtkDataArray::GetRange finds them: VTK 9.2 computes them through its
// generic range machinery, half the time of writing a large mesh. The
// values are VTK's (component ranges skipping NaN, the Euclidean norm's
// range for arrays of several components).
void cacheRanges(vtkUnstructuredGrid* grid);

} // namespace ruppert_mesh
