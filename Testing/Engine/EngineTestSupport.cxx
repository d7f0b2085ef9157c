// EngineTestSupport.cxx
#include "EngineTestSupport.h"

#include "TrianglePolyFile.h"

#include <algorithm>
#include <cmath>
#include <dirent.h>
#include <fstream>
#include <limits>

namespace testsupport
{

std::vector<std::string> dataFileNames()
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(RUPPERT_DATA_DIR))
  {
    while (dirent* entry = readdir(dir))
    {
      const std::string name = entry->d_name;
      if (name.size() > 5 && name.compare(name.size() - 5, 5, ".poly") == 0)
      {
        names.push_back(name);
      }
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

DataInput loadDataInput(const std::string& name)
{
  DataInput d;
  d.name = name;
  const std::string path = std::string(RUPPERT_DATA_DIR) + "/" + name;
  d.mesh = ruppert::readPolyFile(path).mesh;
  std::ifstream in(path);
  std::string line;
  d.area = std::numeric_limits<double>::quiet_NaN();
  double nestingArea = std::numeric_limits<double>::quiet_NaN();
  while (std::getline(in, line) && !line.empty() && line[0] == '#')
  {
    if (line.rfind("# area: ", 0) == 0)
    {
      d.triangleArea = std::stod(line.substr(8));
    }
    if (line.rfind("# area-nesting: ", 0) == 0)
    {
      nestingArea = std::stod(line.substr(16));
    }
    if (line.rfind("# closed: ", 0) == 0)
    {
      d.closed = line.substr(10, 3) == "yes";
    }
  }
  d.area = std::isnan(nestingArea) ? d.triangleArea : nestingArea;
  return d;
}

meshcheck::Pslg verifierInput(const ruppert::MeshInput& input, bool addConvexHull)
{
  meshcheck::Pslg p;
  p.points = input.points;
  p.segments = input.segments;
  p.holes = input.holes;
  if (addConvexHull)
  {
    // Monotone chain in long double: the corpus has no near-collinear hull points.
    const std::size_t n = input.points.size() / 2;
    std::vector<std::uint32_t> ids(n);
    for (std::uint32_t i = 0; i < n; ++i)
    {
      ids[i] = i;
    }
    const double* x = input.points.data();
    std::sort(ids.begin(), ids.end(), [x](std::uint32_t a, std::uint32_t b) {
      return x[2 * a] != x[2 * b] ? x[2 * a] < x[2 * b] : x[2 * a + 1] < x[2 * b + 1];
    });
    auto cross = [x](std::uint32_t o, std::uint32_t a, std::uint32_t b) {
      return (long double)(x[2 * a] - x[2 * o]) * (x[2 * b + 1] - x[2 * o + 1]) -
        (long double)(x[2 * a + 1] - x[2 * o + 1]) * (x[2 * b] - x[2 * o]);
    };
    std::vector<std::uint32_t> hull(2 * n);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], ids[i]) <= 0)
      {
        --k;
      }
      hull[k++] = ids[i];
    }
    for (std::size_t i = n - 1, lower = k + 1; i-- > 0;)
    {
      while (k >= lower && cross(hull[k - 2], hull[k - 1], ids[i]) <= 0)
      {
        --k;
      }
      hull[k++] = ids[i];
    }
    hull.resize(k - 1);
    for (std::size_t i = 0; i < hull.size(); ++i)
    {
      p.segments.push_back(hull[i]);
      p.segments.push_back(hull[(i + 1) % hull.size()]);
    }
  }
  return p;
}

meshcheck::Report verify(const ruppert::MeshOutput& out, const ruppert::MeshInput& input,
  const ruppert::MeshOptions& options, double expectedArea, bool addConvexHull, double smallInputAngleDegrees)
{
  meshcheck::Criteria c;
  c.smallInputAngleDegrees = smallInputAngleDegrees;
  c.minAngleDegrees = options.refine && out.stats.converged ? options.minAngleDegrees : 0.0;
  c.maxArea = out.stats.converged ? options.maxArea : 0.0;
  c.maxEdgeLength = out.stats.converged ? options.maxEdgeLength : 0.0;
  const bool maxAngleBound = options.refine && options.maxAngleDegrees > 0.0 && options.maxAngleDegrees < 180.0;
  c.maxAngleDegrees = maxAngleBound && out.stats.converged ? options.maxAngleDegrees : 0.0;
  c.expectedArea = expectedArea;
  return meshcheck::verifyMesh(out.points, out.triangles, verifierInput(input, addConvexHull), c);
}

void addSquare(ruppert::MeshInput& input, double x0, double y0, double side)
{
  const std::uint32_t first = std::uint32_t(input.points.size() / 2);
  const double xs[4] = { x0, x0 + side, x0 + side, x0 };
  const double ys[4] = { y0, y0, y0 + side, y0 + side };
  for (int i = 0; i < 4; ++i)
  {
    input.points.push_back(xs[i]);
    input.points.push_back(ys[i]);
    input.segments.push_back(first + i);
    input.segments.push_back(first + (i + 1) % 4);
  }
}

namespace
{

// The output triangles for which isOver(corners, centroid x, centroid y) holds.
template <typename Predicate>
std::uint32_t countTriangles(const ruppert::MeshOutput& out, const Predicate& isOver)
{
  std::uint32_t count = 0;
  for (std::size_t t = 0; t < out.triangles.size() / 3; ++t)
  {
    const double* p[3] = { &out.points[2 * out.triangles[3 * t]], &out.points[2 * out.triangles[3 * t + 1]],
      &out.points[2 * out.triangles[3 * t + 2]] };
    const double cx = (p[0][0] + p[1][0] + p[2][0]) / 3.0, cy = (p[0][1] + p[1][1] + p[2][1]) / 3.0;
    count += isOver(p, cx, cy) ? 1u : 0u;
  }
  return count;
}

} // namespace

std::uint32_t trianglesLongerThanField(const ruppert::MeshOutput& out,
  const std::function<double(double x, double y)>& field, double tolerance)
{
  return countTriangles(out, [&](const double* const p[3], double cx, double cy) {
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      longest = std::max(longest, std::hypot(p[k][0] - p[(k + 1) % 3][0], p[k][1] - p[(k + 1) % 3][1]));
    }
    return longest > field(cx, cy) * (1.0 + tolerance);
  });
}

std::uint32_t trianglesLargerThanAreaField(const ruppert::MeshOutput& out,
  const std::function<double(double x, double y)>& field, double tolerance)
{
  return countTriangles(out, [&](const double* const p[3], double cx, double cy) {
    const double area =
      0.5 * std::fabs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
    const double wanted = field(cx, cy);
    return wanted > 0.0 && area > wanted * (1.0 + tolerance);
  });
}

} // namespace testsupport
