# RuppertEngine: the Delaunay refinement engine, usable without VTK. It needs
# only a C++17 compiler and the standard library (threads included): its exact
# predicates are its own expansion arithmetic (ExactArithmetic), not CGAL's.

add_library(RuppertEngine STATIC
  ExactArithmetic.cxx
  Predicates.cxx
  WideInteger.cxx
  WideRangePredicates.cxx
  Triangulation.cxx
  Constraints.cxx
  InputRepair.cxx
  Domain.cxx
  Refinement.cxx
  SegmentSplitting.cxx
  TriangleCriteria.cxx
  ResolutionLimit.cxx
  Relocation.cxx
  EdgeContraction.cxx
  SteinerPoints.cxx
  MeshEstimate.cxx
  Smoothing.cxx
  MeshOutputAssembly.cxx
  RuppertMesher.cxx
  MeshStatisticTable.cxx
  ParallelMesher.cxx
  PartInputs.cxx
  PartPartition.cxx
  PartUnion.cxx
  TrianglePolyFile.cxx
  TriangleValueLookup.cxx
)
# Two kinds of headers. include/ holds the public ones, exactly what
# `cmake --install` puts in <prefix>/include/RuppertMesh (the top-level
# CMakeLists.txt installs the folder): RuppertMesher.h (the pipeline),
# MeshTypes.h (its types), TrianglePolyFile.h (.poly/.node files), and the
# tables of options and statistics that the tool, the filter and the Python
# binding are built from (MeshOptionTable.h, MeshStatisticTable.h). They
# include only each other and the standard library. Every other header here
# is private to the engine: whoever links RuppertEngine sees include/ only.
# A target that needs the engine's insides (the engine's tests, the VTK
# module's parallel driver) adds this folder, ${PROJECT_SOURCE_DIR}/Filters/Engine,
# to its own PRIVATE include directories, by name, so that every such use
# can be found with grep.
target_include_directories(RuppertEngine
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${RUPPERT_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR})
# The error-free transformations (Two-Sum, Two-Product) are exact only if
# the compiler evaluates them as written: no contraction of a * b + c into a
# fused multiply-add other than the std::fma asked for.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(ExactArithmetic.cxx Predicates.cxx
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
# MeshOptions::threads runs the parts of a parallel refinement on std::thread.
find_package(Threads REQUIRED)
target_link_libraries(RuppertEngine PUBLIC Threads::Threads)
target_compile_features(RuppertEngine PUBLIC cxx_std_17)
