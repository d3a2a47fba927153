// The main() of the arrow checks (CMakeLists.txt, shockfrac_module): links, never runs.
int main() {
  return 0;
}
