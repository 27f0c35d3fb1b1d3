// A downstream project: parses a Storage text with the installed libmsk and prints a value.
#include <iostream>
#include <msk/io/storage_file.hpp>
#include <phri/core/error.hpp>
int main() {
  const msk::Table t = msk::ParseStorage("x.sto", "x\nendheader\ntime\ta\n0\t41.5\n");
  std::cout << t.values(0, 0) + 0.5 << "\n";
  return t.values(0, 0) == 41.5 ? 0 : 1;
}
