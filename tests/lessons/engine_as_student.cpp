// A plug-in that fills every slot with the engine's own function, as if a student had written
// each one exactly as the engine does: raystep-student must then give raystep's images and ray
// trees bit for bit, and every lesson's check must pass (tests/lessons/student_build_test.cpp).
#include "student/lesson_api.hpp"

RAYSTEP_PLUG_IN(p) { p = raystep::engine_plug_ins(); }
