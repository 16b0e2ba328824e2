// Writes examples/seed_surface.json: the seed's random surface (NI = 5, NJ = 4, srand(1111),
// heights (random() % 10000) / 5000 - 1), with glibc's generator. cc seed_surface_generator.c && ./a.out
#include <stdio.h>
#include <stdlib.h>
#define NI 5
#define NJ 4
int main(void) {
  srand(1111);
  printf("{\n  \"surface\": {\n    \"points\": [\n");
  for (int i = 0; i <= NI; i++) {
    printf("      [");
    for (int j = 0; j <= NJ; j++) {
      double z = (random() % 10000) / 5000.0 - 1;
      printf("[%d, %d, %.17g]%s", i, j, z, j < NJ ? ", " : "");
    }
    printf("]%s\n", i < NI ? "," : "");
  }
  printf("    ],\n    \"resolution\": [%d, %d]\n  }\n}\n", 10 * NI, 10 * NJ);
  return 0;
}
