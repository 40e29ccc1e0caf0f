// raystep: a ray tracer that teaches. `raystep --help` lists the commands; each has --help.
#include "app.hpp"

int main(int argc, char** argv) {
  return raystep::cli::run_app(argc, argv, "raystep", "raystep: a ray tracer that teaches");
}
