# python/: the compiled part of the Python package ruppertmesh, the module
# ruppertmesh._core (Binding.cxx: numpy arrays to MeshInput and back, the GIL
# released while the engine runs; AttributeInterpolation.cxx for the vertex
# attribute interpolation, located with the engine's TriangleValueLookup; TriangleOutput.cxx and TriangleBinding.cxx for triangulate's
# dictionary: numbering, edges, segments, markers, neighbours, o2 nodes). Everything else of the package is pure Python in
# ruppertmesh/. Added by the top-level CMakeLists when RUPPERT_BUILD_PYTHON is
# ON, which pyproject.toml sets for `pip install .`.
#
# nanobind rather than pybind11: its ndarray type takes and returns numpy
# arrays without copies (an engine vector is handed to numpy with a capsule
# that frees it), its module is a fraction of pybind11's size and compile
# time, and NB_STATIC builds its runtime into this one module.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  # Outside pip (a plain CMake build with RUPPERT_BUILD_PYTHON=ON), ask the
  # interpreter where the nanobind package keeps its CMake files.
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
    OUTPUT_VARIABLE nanobind_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(nanobind CONFIG REQUIRED)

# NOMINSIZE: nanobind would compile these sources with -Os; TriangleOutput.cxx
# does a pass over every triangle of every triangulate() call.
nanobind_add_module(_core NB_STATIC NOMINSIZE
  AttributeInterpolation.cxx
  Binding.cxx
  TriangleBinding.cxx
  TriangleOutput.cxx
)
# The segments' order compares dot products numpy used to make: the same
# roundings, no fused multiply-adds.
# Likewise the attributes' weighted sums (numpy's einsum made them).
set_source_files_properties(TriangleOutput.cxx AttributeInterpolation.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(_core PRIVATE RuppertEngine)
# TriangleValueLookup.h (the per-triangle area bounds' field) is one of the
# engine's private headers: its folder by name (Filters/Engine/CMakeLists.txt).
target_include_directories(_core PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Engine")
install(TARGETS _core LIBRARY DESTINATION ruppertmesh)
