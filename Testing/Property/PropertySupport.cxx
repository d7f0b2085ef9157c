// PropertySupport.cxx
#include "PropertySupport.h"

#include "MeshVerifier.h"

#include <cmath>

namespace property
{

Outcome checkCase(const Case& c)
{
  Outcome outcome;
  ruppert::MeshOutput out;
  const fuzzcheck::Verdict verdict = fuzzcheck::checkEngineCase(c.run, &out);
  outcome.inconclusive = verdict.segmentCheckInconclusive;
  if (!verdict.ok)
  {
    outcome.ok = false;
    outcome.problem = c.name + ": " + verdict.problem;
    return outcome;
  }
  if (verdict.inputError)
  {
    outcome.rejected = true;
    if (!c.mayBeRejected)
    {
      outcome.ok = false;
      outcome.problem = c.name + ": rejected a valid input: " + verdict.errorMessage;
    }
    return outcome;
  }
  outcome.meshed = true;
  // The second look at the same mesh: area, holes, domain.
  outcome.converged = out.stats.converged;
  // At the scale the fuzz checks verify at (see verificationExponent).
  const int exponent = fuzzcheck::verificationExponent(c.run.input, out);
  meshcheck::Pslg pslg;
  pslg.points = fuzzcheck::scaledByPowerOfTwo(c.run.input.points, exponent);
  pslg.segments = c.run.input.segments;
  if (c.checkHoles)
  {
    pslg.holes = fuzzcheck::scaledByPowerOfTwo(c.run.input.holes, exponent);
  }
  meshcheck::Criteria criteria;
  criteria.expectedArea = std::ldexp(c.expectedArea, 2 * exponent);
  criteria.checkDomainByParity = c.boundaryOnly;
  criteria.requireAllSegments = !verdict.segmentCheckInconclusive;
  const meshcheck::Report report =
    meshcheck::verifyMesh(fuzzcheck::scaledByPowerOfTwo(out.points, exponent), out.triangles, pslg, criteria);
  bool failed = false;
  std::string lines;
  for (const std::string& line : report.failures)
  {
    if (verdict.segmentCheckInconclusive && line.rfind("segment", 0) == 0)
    {
      continue;
    }
    failed = true;
    if (lines.size() < 600)
    {
      lines += (lines.empty() ? "" : "; ") + line;
    }
  }
  if (failed)
  {
    outcome.ok = false;
    outcome.problem = c.name + ": " + report.summary() + ": " + lines;
  }
  return outcome;
}

} // namespace property
