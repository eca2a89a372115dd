// Fixture for fw_banned_identifiers_selftest: every line below must be caught.
#include <cstdio>
#include <cstdlib>
int* make() { return new int(3); }
void* grab() { return std::malloc(16); }
void drop(void* p) { free(p); }
void say() { std::printf("hello\n"); }
void boom() { throw 1; }
