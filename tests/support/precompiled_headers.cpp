// The executable that holds the tests' precompiled header (tests/CMakeLists.txt): it compiles with
// the test executables' flags so that they can reuse it. It is never run.
int main() { return 0; }
