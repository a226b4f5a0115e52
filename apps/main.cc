// Placeholder entry point until the CLI lands (cli branch replaces this file).
#include <cstdio>
int main() {
  std::fprintf(stderr, "cfplan: no commands yet\n");
  return 1;
}
