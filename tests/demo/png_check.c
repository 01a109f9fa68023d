/*
 * png_check FILE MIN_COLOURS [WIDTH HEIGHT] — is FILE a PNG (of that size)
 * with at least MIN_COLOURS distinct RGB colours, i.e. a rendered picture
 * rather than a blank or cleared frame? Exit 0 if so, 1 (saying why) if not.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stb_image.h>

static int compare_u32(const void* a, const void* b) {
    const unsigned x = *(const unsigned*)a, y = *(const unsigned*)b;
    return (x > y) - (x < y);
}

int main(int argc, char** argv) {
    if (argc != 3 && argc != 5) {
        fprintf(stderr, "usage: %s FILE MIN_COLOURS [WIDTH HEIGHT]\n", argv[0]);
        return 2;
    }
    int w, h, channels;
    unsigned char* pixels = stbi_load(argv[1], &w, &h, &channels, 3);
    if (!pixels) {
        printf("%s: not a readable image: %s\n", argv[1], stbi_failure_reason());
        return 1;
    }
    if (argc == 5 && (w != atoi(argv[3]) || h != atoi(argv[4]))) {
        printf("%s: %dx%d, expected %sx%s\n", argv[1], w, h, argv[3], argv[4]);
        return 1;
    }
    const size_t n = (size_t)w * (size_t)h;
    unsigned* colours = malloc(n * sizeof *colours);
    if (!colours) return 1;
    for (size_t i = 0; i < n; ++i)
        colours[i] = (unsigned)pixels[3 * i] << 16 | (unsigned)pixels[3 * i + 1] << 8 | pixels[3 * i + 2];
    qsort(colours, n, sizeof *colours, compare_u32);
    size_t distinct = n ? 1 : 0;
    for (size_t i = 1; i < n; ++i) distinct += colours[i] != colours[i - 1];
    const long wanted = atol(argv[2]);
    printf("%s: %dx%d, %zu distinct colours (want >= %ld)\n", argv[1], w, h, distinct, wanted);
    free(colours);
    stbi_image_free(pixels);
    return (long)distinct >= wanted ? 0 : 1;
}
