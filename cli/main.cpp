// Placeholder entry point; the subcommands are registered in cli/commands.cpp.
#include <cstdio>
int main() { std::puts("hexproof"); return 0; }
