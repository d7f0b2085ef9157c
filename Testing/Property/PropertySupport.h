// PropertySupport.h — one property-test case and its check, shared by the
// randomized PSLG test and the rebuilt peer failure inputs.
#pragma once

#include "FuzzChecks.h"

#include <cstdint>
#include <limits>
#include <string>

namespace property
{

struct Case
{
  std::string name;
  fuzzcheck::EngineCase run; // input and options
  // NaN: unknown (e.g. after a translation that rounds the corners).
  double expectedArea = std::numeric_limits<double>::quiet_NaN();
  // Every segment bounds the domain on one side (no interior segment, no
  // dangling one): the verifier may check the domain by the even-odd rule.
  bool boundaryOnly = false;
  // The holes' points lie strictly inside hole faces, off every segment, so
  // the verifier may check that no triangle covers them.
  bool checkHoles = true;
  // An InputError is an acceptable outcome (the transform may collapse it).
  bool mayBeRejected = false;
};

struct Outcome
{
  bool ok = true;
  std::string problem;
  bool meshed = false, rejected = false, converged = false, inconclusive = false;
};

// fuzzcheck::checkEngineCase (one-line InputError or a verified mesh, with
// the angle bound when the run converged), then the area, the holes and the
// domain by parity as far as the case knows them.
Outcome checkCase(const Case& c);

} // namespace property
