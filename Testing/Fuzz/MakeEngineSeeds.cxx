// MakeEngineSeeds.cxx — writes the FuzzEngine seed corpus from .poly files.
//
//   make-engine-seeds OUTPUT_DIR FILE.poly...
//
// Each file (its first 255 points, segments and holes) is fitted onto the
// decoder's int16 grid (fuzzcheck::encodePslg) and written in four variants:
// 20 and 33 degrees, interior domain, and the convex hull with conforming
// segments; budgets of 2000 points. Files that do not parse are skipped.
#include "FuzzChecks.h"
#include "TrianglePolyFile.h"

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: make-engine-seeds OUTPUT_DIR FILE.poly...\n");
    return 2;
  }
  const std::string out = argv[1];
  int written = 0;
  for (int i = 2; i < argc; ++i)
  {
    ruppert::PolyFile file;
    try
    {
      file = ruppert::readPolyFile(argv[i]);
    }
    catch (const std::exception& error)
    {
      std::fprintf(stderr, "make-engine-seeds: skipping %s: %s\n", argv[i], error.what());
      continue;
    }
    std::string base = argv[i];
    base = base.substr(base.find_last_of('/') + 1);
    struct Variant
    {
      const char* suffix;
      double angle;
      std::uint8_t flags;
    };
    const Variant variants[] = { { "q20", 20.0, 0 }, { "q33", 33.0, 0 }, { "hull-conforming", 25.0, 1 | 4 },
      { "far", 28.0, 4 << 4 } };
    for (const Variant& v : variants)
    {
      const auto bytes = fuzzcheck::encodePslg(file.mesh, v.angle, 2000, v.flags);
      std::ofstream seed(out + "/" + base + "." + v.suffix, std::ios::binary);
      seed.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
      written += seed ? 1 : 0;
    }
  }
  std::printf("make-engine-seeds: %d seeds in %s\n", written, out.c_str());
  return written > 0 ? 0 : 1;
}
