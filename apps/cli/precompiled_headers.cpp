// The executable that holds the tools' precompiled header (apps/CMakeLists.txt): it compiles with
// the tools' flags so that they can reuse it. It is never installed or run.
int main() { return 0; }
