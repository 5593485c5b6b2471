// Built only to make the tests' precompiled headers (tests/CMakeLists.txt): an executable, so
// that it is compiled with the tests' flags.
int main() { return 0; }
