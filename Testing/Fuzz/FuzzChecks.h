// FuzzChecks.h — what the fuzz targets check, shared with the regression
// tests that replay their findings.
//
// Each check takes raw bytes, runs one piece of RuppertMesh on them and
// returns a verdict instead of aborting, so that the same code serves the
// libFuzzer targets (FuzzPolyParser.cxx, FuzzEngine.cxx: they abort on a
// failed verdict) and the gtest replay of Testing/Fuzz/regressions/ and of the
// seed corpus under GCC (TestFuzzRegressions.cxx). Crashes, hangs and memory
// errors are the sanitizers' and libFuzzer's to report; these checks catch
// what a sanitizer cannot see: an exception that is not InputError, an error
// message that does not name its file and line or spans several lines, and a
// mesh the independent verifier rejects.
#pragma once

#include "RuppertMesher.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fuzzcheck
{

struct Verdict
{
  bool ok = true;
  std::string problem;      // why not ok (one paragraph)
  bool meshed = false;      // the engine returned a mesh (engine check only)
  bool inputError = false;  // an InputError was raised
  std::string errorMessage; // its message
  ruppert::MeshInput parsed; // what checkPolyText parsed, when it did
  // The verifier's segment check could not decide: the mesh has edges shorter
  // than its segment tolerance (see segmentCheckInconclusive in the .cxx).
  bool segmentCheckInconclusive = false;
};

// .poly / .node parser: parsePolyText either returns or raises an InputError
// whose message is one line starting with "<name>:<line>: ". The bytes are a
// .poly file, or, when the first byte is 0x01, a .node file after that byte
// (so a .poly file is its own seed). A successful parse must hold only finite
// numbers, segment indices in range and arrays of matching sizes.
Verdict checkPolyText(const std::uint8_t* data, std::size_t size);

// What FuzzPolyParser checks: checkPolyText, then, when a small file (at most
// 400 points and 800 segments) parsed, the engine on it at 25 degrees with a
// budget of 1500 Steiner points (its region seeds may ask for any maximum
// area: the budget bounds the run), through checkEngineCase.
Verdict checkPolyThenMesh(const std::uint8_t* data, std::size_t size);

// A small PSLG and a bounded run decoded from fuzz bytes (the layout is in
// FuzzChecks.cxx, decodePslg). Every run has a Steiner budget, so it ends.
struct EngineCase
{
  ruppert::MeshInput input;
  ruppert::MeshOptions options;
};
EngineCase decodePslg(const std::uint8_t* data, std::size_t size);

// The inverse, for seeds: points are quantized onto the int16 grid of the
// decoder (the PSLG is fitted into it), at most 255 points, segments and holes.
std::vector<std::uint8_t> encodePslg(const ruppert::MeshInput& input, double minAngleDegrees,
  std::uint16_t steinerBudget, std::uint8_t flags);

// The engine on the decoded PSLG: generateMesh either raises a one-line
// InputError or returns a mesh that the verifier accepts (structure, segments
// as edge chains, input points as vertices, and, when the run converged, no
// triangle below the angle bound that the engine did not count as fixed by a
// small input angle).
Verdict checkEngineBytes(const std::uint8_t* data, std::size_t size);
// `output`, when given, receives the mesh that was checked.
Verdict checkEngineCase(const EngineCase& engineCase, ruppert::MeshOutput* output = nullptr);

// The power of two that brings the largest coordinate of the input and the
// output into [0.5, 1). The verifier's exact orientation signs are exact only
// while products of coordinate differences stay normal numbers: at 1e-150
// they underflow (and at 1e150 squared lengths approach overflow). Scaling by
// a power of two changes no sign, no ratio and no angle, so every mesh is
// verified at this scale.
int verificationExponent(const ruppert::MeshInput& input, const ruppert::MeshOutput& output);
std::vector<double> scaledByPowerOfTwo(const std::vector<double>& values, int exponent);

} // namespace fuzzcheck
