// FuzzPolyParser.cxx — libFuzzer target: the .poly/.node reader, then the
// engine on whatever parsed.
//
// Bytes are .poly text (or .node text after a 0x01 byte). parsePolyText must
// return a consistent PolyFile or raise a one-line "file:line: reason"
// InputError; a small file that parses is then meshed with a Steiner budget
// and the mesh verified, as the CLI would mesh it
// (fuzzcheck::checkPolyThenMesh).
#include "FuzzChecks.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const fuzzcheck::Verdict verdict = fuzzcheck::checkPolyThenMesh(data, size);
  if (!verdict.ok)
  {
    std::fprintf(stderr, "FuzzPolyParser: %s\n", verdict.problem.c_str());
    std::abort();
  }
  return 0;
}
