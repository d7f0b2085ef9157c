// TrianglePolyFile.cxx — reading and writing Shewchuk's Triangle .poly and .node files.
//
// The reader is line oriented, as Triangle's own is: every record (a header,
// a vertex, a segment, a hole, a region) is one line, `#` starts a comment,
// and lines without tokens are skipped. Where this reader is stricter or
// more lenient than Triangle, it says so at the place it decides:
//   - header lines may stop after their count; the missing fields take
//     Triangle's defaults (dimension 2, no attributes, no markers);
//   - a record line must hold every field its header announced (Triangle
//     quietly fills missing attributes and markers with zeros; here a short
//     line is an error, so a miscounted file is caught where it goes wrong);
//   - extra tokens at the end of a record are ignored, as Triangle does;
//   - region lines may omit the maximum area, or the attribute and the area;
//   - anything after the last section is ignored.
//
// Counts read from the file are never used to size storage on their own: a
// count can only reserve as many records as the remaining text could hold,
// so a header that claims 10^12 vertices fails as truncated at the end of the
// text instead of allocating.
//
// Numbers are parsed with std::from_chars, which is locale independent (a
// ParaView process may run with a comma as decimal separator) and reads the
// same decimal syntax as strtod. The writer uses std::to_chars, which prints
// the shortest text that reads back as the same double, so a write/read
// round trip is bit exact.
#include "TrianglePolyFile.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>

namespace ruppert
{
namespace
{

// ---------------------------------------------------------------------------
// Lines and tokens

// Walks the text one record line at a time. Each line is cut at `#` and
// split at blanks into tokens that point into the text (no copies).
class LineReader
{
public:
  LineReader(const std::string& text, const std::string& name)
    : cursor_(text.data())
    , end_(text.data() + text.size())
    , name_(name)
  {
    tokens_.reserve(16);
  }

  // Advances to the next line that holds at least one token. Returns false
  // at the end of the text; line() then names the last line of the text.
  bool nextRecord()
  {
    while (cursor_ < end_)
    {
      ++line_;
      const char* lineEnd =
        static_cast<const char*>(std::memchr(cursor_, '\n', static_cast<std::size_t>(end_ - cursor_)));
      if (!lineEnd)
      {
        lineEnd = end_;
      }
      const char* dataEnd = static_cast<const char*>(
        std::memchr(cursor_, '#', static_cast<std::size_t>(lineEnd - cursor_)));
      if (!dataEnd)
      {
        dataEnd = lineEnd;
      }
      tokens_.clear();
      const char* p = cursor_;
      while (p < dataEnd)
      {
        while (p < dataEnd && isBlank(*p))
        {
          ++p;
        }
        const char* tokenBegin = p;
        while (p < dataEnd && !isBlank(*p))
        {
          ++p;
        }
        if (p > tokenBegin)
        {
          tokens_.emplace_back(tokenBegin, static_cast<std::size_t>(p - tokenBegin));
        }
      }
      cursor_ = lineEnd < end_ ? lineEnd + 1 : end_;
      if (!tokens_.empty())
      {
        return true;
      }
    }
    tokens_.clear();
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t line() const { return std::max<std::size_t>(line_, 1); }
  const std::string& name() const { return name_; }
  std::size_t bytesLeft() const { return static_cast<std::size_t>(end_ - cursor_); }

  // Throws InputError "<name>:<line>: <reason>" for the current line (or, at
  // the end of the text, its last line).
  [[noreturn]] void fail(const std::string& reason) const
  {
    throw InputError(name_ + ":" + std::to_string(line()) + ": " + reason);
  }

private:
  static bool isBlank(char c)
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

  const char* cursor_;
  const char* end_;
  const std::string& name_;
  std::size_t line_ = 0;
  std::vector<std::string_view> tokens_;
};

// A token as it appears in a message: quoted, shortened if it is long, with
// control bytes replaced so the message stays on one line.
std::string quoted(std::string_view token)
{
  constexpr std::size_t kMaxShown = 40;
  std::string shown(token.substr(0, kMaxShown));
  for (char& c : shown)
  {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    {
      c = '?';
    }
  }
  if (token.size() > kMaxShown)
  {
    shown += "...";
  }
  return "'" + shown + "'";
}

// What a number is, for messages: "vertex 3 x coordinate", "segment count".
// Formatted only when something goes wrong, so the hot loops build no strings.
struct Field
{
  const char* record = nullptr; // "vertex", "segment", ... or nullptr for a header field
  std::int64_t recordId = 0;
  const char* name = "";

  std::string describe() const
  {
    if (!record)
    {
      return name;
    }
    return std::string(record) + " " + std::to_string(recordId) + " " + name;
  }
};

// from_chars does not take a leading '+', strtod does: accept "+3" and "+.5"
// (but not "+-3").
std::string_view withoutPlus(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
  {
    token.remove_prefix(1);
  }
  return token;
}

std::int64_t parseInteger(const LineReader& reader, std::string_view token, const Field& field)
{
  const std::string_view digits = withoutPlus(token);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range && end == digits.data() + digits.size())
  {
    reader.fail(field.describe() + ": integer " + quoted(token) + " is out of range");
  }
  if (error != std::errc() || end != digits.data() + digits.size())
  {
    reader.fail(field.describe() + ": expected an integer, found " + quoted(token));
  }
  return value;
}

// A count in a header: a non-negative integer.
std::int64_t parseCount(const LineReader& reader, std::string_view token, const Field& field)
{
  const std::int64_t count = parseInteger(reader, token, field);
  if (count < 0)
  {
    reader.fail(field.describe() + ": negative count " + std::to_string(count));
  }
  return count;
}

// A boundary marker flag in a header: 0 or 1.
bool parseMarkerFlag(const LineReader& reader, std::string_view token, const Field& field)
{
  const std::int64_t flag = parseInteger(reader, token, field);
  if (flag != 0 && flag != 1)
  {
    reader.fail(field.describe() + " must be 0 or 1, found " + std::to_string(flag));
  }
  return flag == 1;
}

std::int32_t parseMarker(const LineReader& reader, std::string_view token, const Field& field)
{
  const std::int64_t marker = parseInteger(reader, token, field);
  if (marker < std::numeric_limits<std::int32_t>::min() ||
    marker > std::numeric_limits<std::int32_t>::max())
  {
    reader.fail(field.describe() + " " + quoted(token) + " does not fit in 32 bits");
  }
  return static_cast<std::int32_t>(marker);
}

// A finite double. NaN and infinities are refused whether they are spelled
// out ("nan", "inf") or arise from overflow ("1e999"); an underflow ("1e-999")
// is accepted as the nearest double, as strtod gives it.
double parseReal(const LineReader& reader, std::string_view token, const Field& field)
{
  const std::string_view number = withoutPlus(token);
  const char* const numberEnd = number.data() + number.size();
  double value = 0.0;
  const auto [end, error] =
    std::from_chars(number.data(), numberEnd, value, std::chars_format::general);
  if (end != numberEnd || (error != std::errc() && error != std::errc::result_out_of_range))
  {
    reader.fail(field.describe() + ": expected a number, found " + quoted(token));
  }
  if (error == std::errc::result_out_of_range)
  {
    // from_chars does not say which way the value left the range; strtod
    // does (HUGE_VAL on overflow, a tiny or zero value on underflow). The
    // token already matched the decimal syntax, so strtod reads all of it.
    const std::string copy(number);
    char* strtodEnd = nullptr;
    value = std::strtod(copy.c_str(), &strtodEnd);
    if (strtodEnd != copy.c_str() + copy.size())
    {
      reader.fail(field.describe() + ": expected a number, found " + quoted(token));
    }
  }
  if (!std::isfinite(value))
  {
    reader.fail(field.describe() + " " + quoted(token) + " is not a finite number");
  }
  return value;
}

// How many records to reserve for a section that claims `count`: never more
// than the rest of the text could hold at `minBytesPerRecord` bytes each.
std::size_t boundedReserve(std::int64_t count, const LineReader& reader, std::size_t minBytesPerRecord)
{
  const std::size_t fit = reader.bytesLeft() / minBytesPerRecord + 1;
  return std::min(static_cast<std::size_t>(count), fit);
}

std::string plural(std::int64_t n, const char* singular, const char* pluralForm)
{
  return std::to_string(n) + " " + (n == 1 ? singular : pluralForm);
}

// ---------------------------------------------------------------------------
// Sections

// Reads the node section: "<#vertices> [dimension] [#attributes] [#markers]"
// and the vertex lines. Returns false, having read only the header, when a
// .poly file's vertex count is 0: its vertices are in the .node file.
bool readVertices(LineReader& reader, PolyFile& file, bool isNodeFile)
{
  if (!reader.nextRecord())
  {
    reader.fail("empty file: no vertex count line");
  }
  const std::vector<std::string_view>& header = reader.tokens();
  const std::int64_t count = parseCount(reader, header[0], Field{ nullptr, 0, "vertex count" });
  if (count == 0 && !isNodeFile)
  {
    // Triangle ignores the rest of this header: the .node file has its own.
    return false;
  }
  const std::size_t headerLine = reader.line();
  if (header.size() > 1)
  {
    const std::int64_t dimension = parseInteger(reader, header[1], Field{ nullptr, 0, "dimension" });
    if (dimension != 2)
    {
      reader.fail("dimension must be 2, found " + std::to_string(dimension));
    }
  }
  std::int64_t attributeCount = 0;
  if (header.size() > 2)
  {
    attributeCount = parseCount(reader, header[2], Field{ nullptr, 0, "attribute count" });
    if (attributeCount > std::numeric_limits<std::uint32_t>::max())
    {
      reader.fail("attribute count " + std::to_string(attributeCount) + " is too large");
    }
  }
  const bool hasMarkers =
    header.size() > 3 && parseMarkerFlag(reader, header[3], Field{ nullptr, 0, "vertex marker flag" });

  file.vertexAttributeCount = static_cast<std::uint32_t>(attributeCount);
  file.hasVertexMarkers = hasMarkers;
  const std::size_t attributes = static_cast<std::size_t>(attributeCount);
  const std::size_t fieldsPerLine = 3 + attributes + (hasMarkers ? 1 : 0);

  // The shortest vertex line is "0 0 0" and a newline: 6 bytes. Each further
  // field adds at least 2 bytes.
  const std::size_t reserve = boundedReserve(count, reader, 6 + 2 * (fieldsPerLine - 3));
  file.mesh.points.reserve(2 * reserve);
  file.vertexIds.reserve(reserve);
  // Attributes are 2 bytes of text each at least; that bounds them too.
  file.vertexAttributes.reserve(std::min(reserve * attributes, reader.bytesLeft() / 2));
  if (hasMarkers)
  {
    file.vertexMarkers.reserve(reserve);
  }
  // Where each vertex was read, to point a duplicate id at its first use.
  std::vector<std::size_t> vertexLines;
  vertexLines.reserve(reserve);

  for (std::int64_t i = 0; i < count; ++i)
  {
    if (!reader.nextRecord())
    {
      reader.fail("truncated: expected " + plural(count, "vertex", "vertices") + ", found " +
        std::to_string(i));
    }
    const std::vector<std::string_view>& tokens = reader.tokens();
    if (tokens.size() < fieldsPerLine)
    {
      reader.fail("too few values for a vertex: expected " + std::to_string(fieldsPerLine) +
        " (id x y" + (attributes ? ", " + plural(attributeCount, "attribute", "attributes") : "") +
        (hasMarkers ? ", marker" : "") + "), found " + std::to_string(tokens.size()) +
        " (line " + std::to_string(headerLine) + " announced " +
        plural(count, "vertex", "vertices") + ", " + std::to_string(i) + " read so far)");
    }
    const std::int64_t id = parseInteger(reader, tokens[0], Field{ nullptr, 0, "vertex id" });
    if (i == 0)
    {
      // The first id fixes the numbering: 0-based or 1-based.
      if (id != 0 && id != 1)
      {
        reader.fail("first vertex id must be 0 or 1, found " + std::to_string(id));
      }
      file.firstIndex = static_cast<int>(id);
    }
    else if (id != file.firstIndex + i)
    {
      if (id >= file.firstIndex && id < file.firstIndex + i)
      {
        reader.fail("duplicate vertex id " + std::to_string(id) + " (first used on line " +
          std::to_string(vertexLines[static_cast<std::size_t>(id - file.firstIndex)]) + ")");
      }
      reader.fail("vertex id " + std::to_string(id) + " out of order: expected " +
        std::to_string(file.firstIndex + i) + " (ids run consecutively from " +
        std::to_string(file.firstIndex) + ")");
    }
    if (file.mesh.points.size() / 2 >= std::numeric_limits<std::uint32_t>::max())
    {
      reader.fail("too many vertices for 32-bit indices");
    }
    file.mesh.points.push_back(parseReal(reader, tokens[1], Field{ "vertex", id, "x coordinate" }));
    file.mesh.points.push_back(parseReal(reader, tokens[2], Field{ "vertex", id, "y coordinate" }));
    for (std::size_t a = 0; a < attributes; ++a)
    {
      file.vertexAttributes.push_back(parseReal(reader, tokens[3 + a], Field{ "vertex", id, "attribute" }));
    }
    if (hasMarkers)
    {
      file.vertexMarkers.push_back(
        parseMarker(reader, tokens[3 + attributes], Field{ "vertex", id, "boundary marker" }));
    }
    file.vertexIds.push_back(id);
    vertexLines.push_back(reader.line());
  }
  return true;
}

// Reads "<#segments> [#markers]" and the segment lines; endpoints become
// 0-based indices into the vertices already read. `noVertexHint` explains an
// empty vertex list in out-of-range messages.
void readSegments(LineReader& reader, PolyFile& file, const std::string& noVertexHint)
{
  if (!reader.nextRecord())
  {
    reader.fail("truncated: missing the segment count line");
  }
  const std::vector<std::string_view>& header = reader.tokens();
  const std::int64_t count = parseCount(reader, header[0], Field{ nullptr, 0, "segment count" });
  const bool hasMarkers =
    header.size() > 1 && parseMarkerFlag(reader, header[1], Field{ nullptr, 0, "segment marker flag" });
  file.hasSegmentMarkers = hasMarkers;
  const std::size_t fieldsPerLine = hasMarkers ? 4 : 3;

  const std::int64_t vertexCount = static_cast<std::int64_t>(file.mesh.points.size() / 2);
  const std::int64_t firstIndex = file.firstIndex;
  const std::size_t reserve = boundedReserve(count, reader, 2 * fieldsPerLine);
  file.mesh.segments.reserve(2 * reserve);
  if (hasMarkers)
  {
    file.segmentMarkers.reserve(reserve);
  }

  for (std::int64_t i = 0; i < count; ++i)
  {
    if (!reader.nextRecord())
    {
      reader.fail("truncated: expected " + plural(count, "segment", "segments") + ", found " +
        std::to_string(i));
    }
    const std::vector<std::string_view>& tokens = reader.tokens();
    if (tokens.size() < fieldsPerLine)
    {
      reader.fail("too few values for a segment: expected " + std::to_string(fieldsPerLine) +
        (hasMarkers ? " (id a b marker)" : " (id a b)") + ", found " + std::to_string(tokens.size()));
    }
    const std::int64_t id = parseInteger(reader, tokens[0], Field{ nullptr, 0, "segment id" });
    for (int end = 1; end <= 2; ++end)
    {
      const std::int64_t endpoint = parseInteger(reader, tokens[end], Field{ "segment", id, "endpoint" });
      // Translate the file's numbering to 0-based indices.
      if (endpoint < firstIndex || endpoint - firstIndex >= vertexCount)
      {
        std::string range = vertexCount == 0
          ? "there are no vertices" + noVertexHint
          : "vertices are numbered " + std::to_string(firstIndex) + ".." +
            std::to_string(firstIndex + vertexCount - 1);
        reader.fail("segment " + std::to_string(id) + ": endpoint index " + std::to_string(endpoint) +
          " is out of range (" + range + ")");
      }
      file.mesh.segments.push_back(static_cast<std::uint32_t>(endpoint - firstIndex));
    }
    if (hasMarkers)
    {
      file.segmentMarkers.push_back(parseMarker(reader, tokens[3], Field{ "segment", id, "boundary marker" }));
    }
  }
}

// Reads "<#holes>" and the hole lines "<id> <x> <y>".
void readHoles(LineReader& reader, PolyFile& file)
{
  if (!reader.nextRecord())
  {
    reader.fail("truncated: missing the hole count line");
  }
  const std::int64_t count = parseCount(reader, reader.tokens()[0], Field{ nullptr, 0, "hole count" });
  file.mesh.holes.reserve(2 * boundedReserve(count, reader, 6));
  for (std::int64_t i = 0; i < count; ++i)
  {
    if (!reader.nextRecord())
    {
      reader.fail("truncated: expected " + plural(count, "hole", "holes") + ", found " + std::to_string(i));
    }
    const std::vector<std::string_view>& tokens = reader.tokens();
    if (tokens.size() < 3)
    {
      reader.fail("too few values for a hole: expected 3 (id x y), found " + std::to_string(tokens.size()));
    }
    const std::int64_t id = parseInteger(reader, tokens[0], Field{ nullptr, 0, "hole id" });
    file.mesh.holes.push_back(parseReal(reader, tokens[1], Field{ "hole", id, "x coordinate" }));
    file.mesh.holes.push_back(parseReal(reader, tokens[2], Field{ "hole", id, "y coordinate" }));
  }
}

// Reads the optional region section: "<#regions>" and the lines
// "<id> <x> <y> [attribute] [maximum area]". A missing attribute is 0 and a
// missing (or negative) maximum area means the region has no area bound.
void readRegions(LineReader& reader, PolyFile& file)
{
  if (!reader.nextRecord())
  {
    return; // the section is optional
  }
  const std::int64_t count = parseCount(reader, reader.tokens()[0], Field{ nullptr, 0, "region count" });
  file.mesh.regions.reserve(boundedReserve(count, reader, 6));
  for (std::int64_t i = 0; i < count; ++i)
  {
    if (!reader.nextRecord())
    {
      reader.fail("truncated: expected " + plural(count, "region", "regions") + ", found " +
        std::to_string(i));
    }
    const std::vector<std::string_view>& tokens = reader.tokens();
    if (tokens.size() < 3)
    {
      reader.fail("too few values for a region: expected at least 3 (id x y [attribute] [max area]), found " +
        std::to_string(tokens.size()));
    }
    const std::int64_t id = parseInteger(reader, tokens[0], Field{ nullptr, 0, "region id" });
    RegionSeed region;
    region.x = parseReal(reader, tokens[1], Field{ "region", id, "x coordinate" });
    region.y = parseReal(reader, tokens[2], Field{ "region", id, "y coordinate" });
    if (tokens.size() > 3)
    {
      region.attribute = parseReal(reader, tokens[3], Field{ "region", id, "attribute" });
    }
    if (tokens.size() > 4)
    {
      region.maxArea = parseReal(reader, tokens[4], Field{ "region", id, "maximum area" });
    }
    file.mesh.regions.push_back(region);
  }
}

// ---------------------------------------------------------------------------
// Files

bool endsWithIgnoringCase(const std::string& text, const char* suffix)
{
  const std::size_t n = std::strlen(suffix);
  if (text.size() < n)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const char a = text[text.size() - n + i];
    const char lower = (a >= 'A' && a <= 'Z') ? static_cast<char>(a - 'A' + 'a') : a;
    if (lower != suffix[i])
    {
      return false;
    }
  }
  return true;
}

bool readWholeFile(const std::string& path, std::string& text)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0)
  {
    return false;
  }
  in.seekg(0, std::ios::beg);
  text.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(&text[0], size))
  {
    return false;
  }
  return true;
}

std::string readTextOrThrow(const std::string& path)
{
  std::string text;
  if (!readWholeFile(path, text))
  {
    throw InputError("cannot open " + path);
  }
  return text;
}

// The .node file Triangle reads for a .poly file with zero vertices: the same
// name with the extension replaced.
std::string neighbouringNodePath(const std::string& polyPath)
{
  const std::string base =
    endsWithIgnoringCase(polyPath, ".poly") ? polyPath.substr(0, polyPath.size() - 5) : polyPath;
  return base + ".node";
}

// The whole reader. `nodePath` is where the vertices of a .poly file with zero
// vertices are looked for (nullptr when parsing text without a file system).
PolyFile parse(const std::string& text, const std::string& name, bool isNodeFile, const std::string* nodePath)
{
  PolyFile file;
  LineReader reader(text, name);
  const bool verticesHere = readVertices(reader, file, isNodeFile);
  if (isNodeFile)
  {
    return file;
  }
  std::string noVertexHint;
  if (!verticesHere)
  {
    std::string nodeText;
    if (nodePath && readWholeFile(*nodePath, nodeText))
    {
      PolyFile nodes = parse(nodeText, *nodePath, true, nullptr);
      file.mesh.points = std::move(nodes.mesh.points);
      file.vertexIds = std::move(nodes.vertexIds);
      file.vertexAttributeCount = nodes.vertexAttributeCount;
      file.vertexAttributes = std::move(nodes.vertexAttributes);
      file.hasVertexMarkers = nodes.hasVertexMarkers;
      file.vertexMarkers = std::move(nodes.vertexMarkers);
      file.firstIndex = nodes.firstIndex;
    }
    else if (nodePath)
    {
      noVertexHint = ": the vertex count 0 means the vertices are in " + *nodePath + ", which cannot be opened";
    }
    else
    {
      noVertexHint = ": the vertex count 0 means the vertices are in the .node file of the same name;"
                     " read the file with readPolyFile";
    }
  }
  readSegments(reader, file, noVertexHint);
  readHoles(reader, file);
  readRegions(reader, file);
  return file;
}

// ---------------------------------------------------------------------------
// Writing

void appendNumber(std::string& out, double value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void appendNumber(std::string& out, std::uint64_t value)
{
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

// Refuses what the reader would refuse, so every file written can be read back.
void checkWritable(const MeshInput& input)
{
  if (input.points.size() % 2 != 0)
  {
    throw InputError("cannot write .poly: the point array has an odd length");
  }
  if (input.segments.size() % 2 != 0)
  {
    throw InputError("cannot write .poly: the segment array has an odd length");
  }
  if (input.holes.size() % 2 != 0)
  {
    throw InputError("cannot write .poly: the hole array has an odd length");
  }
  for (std::size_t i = 0; i < input.points.size(); ++i)
  {
    if (!std::isfinite(input.points[i]))
    {
      throw InputError("cannot write .poly: point " + std::to_string(i / 2) + " has a non-finite coordinate");
    }
  }
  const std::size_t pointCount = input.points.size() / 2;
  for (std::size_t i = 0; i < input.segments.size(); ++i)
  {
    if (input.segments[i] >= pointCount)
    {
      throw InputError("cannot write .poly: segment " + std::to_string(i / 2) + " refers to point " +
        std::to_string(input.segments[i]) + " of " + std::to_string(pointCount));
    }
  }
  for (std::size_t i = 0; i < input.holes.size(); ++i)
  {
    if (!std::isfinite(input.holes[i]))
    {
      throw InputError("cannot write .poly: hole " + std::to_string(i / 2) + " has a non-finite coordinate");
    }
  }
  for (std::size_t i = 0; i < input.regions.size(); ++i)
  {
    const RegionSeed& r = input.regions[i];
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.attribute) || !std::isfinite(r.maxArea))
    {
      throw InputError("cannot write .poly: region " + std::to_string(i) + " has a non-finite value");
    }
  }
}

} // namespace

PolyFile parsePolyText(const std::string& text, const std::string& name, bool isNodeFile)
{
  return parse(text, name, isNodeFile, nullptr);
}

PolyFile readPolyFile(const std::string& path)
{
  const std::string text = readTextOrThrow(path);
  const bool isNodeFile = endsWithIgnoringCase(path, ".node");
  if (isNodeFile)
  {
    return parse(text, path, true, nullptr);
  }
  const std::string nodePath = neighbouringNodePath(path);
  return parse(text, path, false, &nodePath);
}

void writePolyFile(const std::string& path, const MeshInput& input)
{
  checkWritable(input);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out)
  {
    throw std::runtime_error("cannot write " + path);
  }
  bool ok = true;
  std::string buffer;
  constexpr std::size_t kFlushAt = 1 << 20;
  auto flushIfFull = [&](bool force) {
    if (buffer.size() >= kFlushAt || (force && !buffer.empty()))
    {
      ok = ok && std::fwrite(buffer.data(), 1, buffer.size(), out) == buffer.size();
      buffer.clear();
    }
  };
  auto endLine = [&]() {
    buffer += '\n';
    flushIfFull(false);
  };

  const std::size_t pointCount = input.points.size() / 2;
  const std::size_t segmentCount = input.segments.size() / 2;
  const std::size_t holeCount = input.holes.size() / 2;

  buffer += "# Triangle .poly file written by RuppertMesh (0-based)\n";
  buffer += "# <#vertices> <dimension> <#attributes> <#boundary markers>\n";
  appendNumber(buffer, std::uint64_t{ pointCount });
  buffer += " 2 0 0\n";
  for (std::size_t i = 0; i < pointCount; ++i)
  {
    appendNumber(buffer, std::uint64_t{ i });
    buffer += ' ';
    appendNumber(buffer, input.points[2 * i]);
    buffer += ' ';
    appendNumber(buffer, input.points[2 * i + 1]);
    endLine();
  }
  buffer += "# <#segments> <#boundary markers>\n";
  appendNumber(buffer, std::uint64_t{ segmentCount });
  buffer += " 0\n";
  for (std::size_t i = 0; i < segmentCount; ++i)
  {
    appendNumber(buffer, std::uint64_t{ i });
    buffer += ' ';
    appendNumber(buffer, std::uint64_t{ input.segments[2 * i] });
    buffer += ' ';
    appendNumber(buffer, std::uint64_t{ input.segments[2 * i + 1] });
    endLine();
  }
  buffer += "# <#holes>\n";
  appendNumber(buffer, std::uint64_t{ holeCount });
  buffer += '\n';
  for (std::size_t i = 0; i < holeCount; ++i)
  {
    appendNumber(buffer, std::uint64_t{ i });
    buffer += ' ';
    appendNumber(buffer, input.holes[2 * i]);
    buffer += ' ';
    appendNumber(buffer, input.holes[2 * i + 1]);
    endLine();
  }
  buffer += "# <#regions>, then <id> <x> <y> <attribute> <maximum area (<= 0: none)>\n";
  appendNumber(buffer, std::uint64_t{ input.regions.size() });
  buffer += '\n';
  for (std::size_t i = 0; i < input.regions.size(); ++i)
  {
    const RegionSeed& region = input.regions[i];
    appendNumber(buffer, std::uint64_t{ i });
    buffer += ' ';
    appendNumber(buffer, region.x);
    buffer += ' ';
    appendNumber(buffer, region.y);
    buffer += ' ';
    appendNumber(buffer, region.attribute);
    buffer += ' ';
    appendNumber(buffer, region.maxArea);
    endLine();
  }
  flushIfFull(true);
  ok = (std::fclose(out) == 0) && ok;
  if (!ok)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

} // namespace ruppert
