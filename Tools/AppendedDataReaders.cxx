// AppendedDataReaders.cxx — see the header for why the parser is replaced.
#include "AppendedDataReaders.h"

#include "CommandLine.h"

#include "vtkObjectFactory.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLRectilinearGridReader.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <expat.h>

namespace ruppert_mesh
{

namespace
{

// vtkXMLDataParser whose expat parser reports every token as soon as it is
// complete, so that the parse stops at <AppendedData> before the raw bytes.
class ImmediateTokenParser : public vtkXMLDataParser
{
public:
  static ImmediateTokenParser* New();
  vtkTypeMacro(ImmediateTokenParser, vtkXMLDataParser);

protected:
  int CreateParser() override
  {
    const int created = this->Superclass::CreateParser();
#if RUPPERT_EXPAT_HAS_REPARSE_DEFERRAL
    if (created && this->Parser)
    {
      XML_SetReparseDeferralEnabled(static_cast<XML_Parser>(this->Parser), XML_FALSE);
    }
#endif
    return created;
  }
};
vtkStandardNewMacro(ImmediateTokenParser);

// Reader (one of VTK's XML dataset readers) parsing with ImmediateTokenParser.
// vtkXMLReader creates its parser in the virtual CreateXMLParser(), once per
// read of the file's header.
template <class Reader>
class ImmediateTokenReader : public Reader
{
public:
  static ImmediateTokenReader* New()
  {
    auto* reader = new ImmediateTokenReader;
    reader->InitializeObjectBase();
    return reader;
  }

protected:
  void CreateXMLParser() override
  {
    if (this->XMLParser)
    {
      this->DestroyXMLParser();
    }
    this->XMLParser = ImmediateTokenParser::New();
  }
};

template <class Reader>
vtkSmartPointer<vtkAlgorithm> readerFor(const std::string& path)
{
  auto reader = vtkSmartPointer<ImmediateTokenReader<Reader>>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

} // namespace

vtkSmartPointer<vtkAlgorithm> makeXmlReader(const std::string& path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".vtp")
  {
    return readerFor<vtkXMLPolyDataReader>(path);
  }
  if (extension == ".vtu")
  {
    return readerFor<vtkXMLUnstructuredGridReader>(path);
  }
  if (extension == ".vti")
  {
    return readerFor<vtkXMLImageDataReader>(path);
  }
  if (extension == ".vts")
  {
    return readerFor<vtkXMLStructuredGridReader>(path);
  }
  if (extension == ".vtr")
  {
    return readerFor<vtkXMLRectilinearGridReader>(path);
  }
  return nullptr;
}

} // namespace ruppert_mesh
