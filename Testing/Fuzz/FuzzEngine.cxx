// FuzzEngine.cxx — libFuzzer target: the engine on raw PSLGs.
//
// fuzzcheck::decodePslg turns the bytes into a small PSLG (int16 grid points
// scaled, translated or jittered; segments as index pairs; hole points) and a
// bounded run (angle 0..34 degrees, a Steiner budget of at most 3000, maybe an
// area bound); generateMesh must raise a one-line InputError or return a mesh
// the independent verifier accepts (fuzzcheck::checkEngineBytes).
#include "FuzzChecks.h"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const fuzzcheck::Verdict verdict = fuzzcheck::checkEngineBytes(data, size);
  if (!verdict.ok)
  {
    std::fprintf(stderr, "FuzzEngine: %s\n", verdict.problem.c_str());
    std::abort();
  }
  return 0;
}
