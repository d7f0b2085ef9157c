// AppendedDataReaders.h — VTK XML readers that read the files ParaView 5.11
// writes by default (appended data, raw) on Debian 12.
//
// Debian 12's expat (2.5.0+deb12u*) carries the "reparse deferral" that expat
// 2.6 introduced against quadratic re-parsing: a start tag is reported only
// once enough input follows it. VTK 9.2's parser feeds the file to expat in
// blocks and stops at the start of <AppendedData>, reading the binary bytes
// behind it itself; with deferral the tag's event comes late, expat is fed the
// raw bytes and fails on them ("not well-formed (invalid token)"). ParaView's
// own readers then cannot open its own SaveData output. These readers create
// their expat parser with deferral turned off, as VTK 9.3 does.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;

namespace ruppert_mesh
{

// A reader for the XML VTK file `path` of the type its extension names:
// .vtp, .vtu, .vti, .vts or .vtr (nullptr for another extension).
vtkSmartPointer<vtkAlgorithm> makeXmlReader(const std::string& path);

} // namespace ruppert_mesh
