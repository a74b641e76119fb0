// Must NOT compile: see tests/controller/CMakeLists.txt (controller_cannot_include_mujoco).
#include <mujoco/mujoco.h>

int ForbiddenCheck() { return mjVERSION_HEADER; }
