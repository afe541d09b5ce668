#include "framework/parallel/runtime.hpp"
int main(int argc, char** argv) {
  ispg::Runtime runtime(&argc, &argv);
  return 0;
}
