# Rendering regression test of the ParaView plugin: pvpython under Xvfb
# meshes Data/letter-a.poly with the Ruppert Mesh filter, draws it coloured by
# MinAngle with a fixed camera and image size and compares the picture with
# RuppertMeshLetterA.png (RenderRuppertMesh.py; README.md tells how to
# regenerate the baseline). A second run with the camera rolled by 2 degrees
# must be told apart from the baseline, so the comparison can fail.
#
# Every test that needs an X server takes RESOURCE_LOCK xvfb: one
# X run at a time (Testing/xvfb-run-free.sh also lets Xvfb choose a free display).
if(NOT TARGET RuppertMesh)
  return()
endif()

# ruppert_pvpython: set once in Testing/CMakeLists.txt.
# xvfb-run-free.sh lets Xvfb pick a free display itself (-displayfd), so no
# two X runs on the machine can collide on one display as `xvfb-run -a` can.
find_program(RUPPERT_XVFB Xvfb)
if(RUPPERT_XVFB)
  set(RUPPERT_XVFB_RUN "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-free.sh")
endif()
if(NOT RUPPERT_XVFB_RUN)
  message(WARNING "xvfb-run not found: the rendering tests are not added "
    "(scripts/setup.sh installs xvfb)")
  return()
endif()

set(ruppert_render_command
  "${RUPPERT_XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
  ${ruppert_pvpython} "${CMAKE_CURRENT_SOURCE_DIR}/RenderRuppertMesh.py"
    --plugin "$<TARGET_FILE:RuppertMesh>"
    --data "${PROJECT_SOURCE_DIR}/Data/letter-a.poly"
    --baseline "${CMAKE_CURRENT_SOURCE_DIR}/RuppertMeshLetterA.png")

add_test(NAME Rendering.RuppertMeshLetterA
  COMMAND ${ruppert_render_command}
    --output "${CMAKE_CURRENT_BINARY_DIR}/RuppertMeshLetterA.png")
add_test(NAME Rendering.CameraRollIsDetected
  COMMAND ${ruppert_render_command}
    --output "${CMAKE_CURRENT_BINARY_DIR}/RuppertMeshLetterA-rolled.png"
    --roll 2 --expect-difference)
set_tests_properties(Rendering.RuppertMeshLetterA Rendering.CameraRollIsDetected PROPERTIES
  RESOURCE_LOCK xvfb
  TIMEOUT 180)
