// gur: certified on-line geometric uncertainty reduction for planar
// robotic assembly. The program is cli/app.cpp's run_program().
#include "app.hpp"

int main(int argc, char** argv) { return gur::cli::run_program(argc, argv); }
