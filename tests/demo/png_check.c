/*
 * png_check FILE MIN_COLOURS [WIDTH HEIGHT] — is FILE a PNG (of that size)
 * with at least MIN_COLOURS distinct RGB colours, i.e. a rendered picture
 * rather than a blank or cleared frame? Exit 0 if so, 1 (saying why) if not.
 *
 * png_check --panels-differ FILE GAP MIN_PERCENT MAX_PERCENT [PANELS A B] —
 * FILE is two panels (or PANELS) side by side, GAP pixels apart: do between
 * MIN_PERCENT and MAX_PERCENT of a panel's pixels differ from the other's
 * (panel A's from panel B's, counted from 0; by more than 24/255 in a
 * channel)? For a comparison that must show something added in one place,
 * and the rest the same. The top eighth, where the panels' labels are, is
 * left out.
 *
 * png_check --differ A B MIN_PERCENT MAX_PERCENT — the same for two
 * pictures of one size, whole.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stb_image.h>

static int compare_u32(const void* a, const void* b) {
    const unsigned x = *(const unsigned*)a, y = *(const unsigned*)b;
    return (x > y) - (x < y);
}

/* The percentage of pixels in rows [y0, y1) of a width-pixel-wide region
 * that differ between a and b (rows `stride` pixels apart in both) by more
 * than 24/255 in a channel. */
static double percent_differing(const unsigned char* a, const unsigned char* b, int stride, int width, int y0, int y1) {
    long differing = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = 3 * ((size_t)y * (size_t)stride + (size_t)x);
            int differs = 0;
            for (int c = 0; c < 3; ++c) differs |= abs((int)a[i + c] - (int)b[i + c]) > 24;
            differing += differs;
        }
    return 100.0 * (double)differing / ((double)width * (double)(y1 - y0));
}

static int within(const char* what, double percent, const char* min_percent, const char* max_percent) {
    const double lo = atof(min_percent), hi = atof(max_percent);
    printf("%s: %.2f%% of the pixels differ (want %.2f..%.2f%%)\n", what, percent, lo, hi);
    return percent >= lo && percent <= hi ? 0 : 1;
}

static unsigned char* load(const char* file, int* w, int* h) {
    int channels;
    unsigned char* pixels = stbi_load(file, w, h, &channels, 3);
    if (!pixels) printf("%s: not a readable image: %s\n", file, stbi_failure_reason());
    return pixels;
}

/* --panels-differ FILE GAP MIN MAX [PANELS A B] */
static int panels_differ(int argc, char** argv) {
    const int gap = atoi(argv[3]), panels = argc == 9 ? atoi(argv[6]) : 2;
    const int a = argc == 9 ? atoi(argv[7]) : 0, b = argc == 9 ? atoi(argv[8]) : 1;
    if (panels < 2 || a < 0 || b < 0 || a >= panels || b >= panels || a == b) {
        printf("--panels-differ: panels %d and %d of %d?\n", a, b, panels);
        return 2;
    }
    int w, h;
    unsigned char* pixels = load(argv[2], &w, &h);
    if (!pixels) return 1;
    const int panel = (w - (panels - 1) * gap) / panels;
    const double percent = percent_differing(pixels + 3 * (size_t)(a * (panel + gap)),
                                             pixels + 3 * (size_t)(b * (panel + gap)), w, panel, h / 8, h);
    stbi_image_free(pixels);
    char what[1100];
    snprintf(what, sizeof what, "%s, its panels %d and %d below their top eighth", argv[2], a, b);
    return within(what, percent, argv[4], argv[5]);
}

/* --differ A B MIN MAX */
static int files_differ(char** argv) {
    int w, h, w2, h2;
    unsigned char* a = load(argv[2], &w, &h);
    unsigned char* b = a ? load(argv[3], &w2, &h2) : NULL;
    int status = 1;
    if (b && (w != w2 || h != h2))
        printf("%s is %dx%d, %s %dx%d\n", argv[2], w, h, argv[3], w2, h2);
    else if (b) {
        char what[2200];
        snprintf(what, sizeof what, "%s against %s", argv[2], argv[3]);
        status = within(what, percent_differing(a, b, w, w, 0, h), argv[4], argv[5]);
    }
    stbi_image_free(a);
    stbi_image_free(b);
    return status;
}

int main(int argc, char** argv) {
    if ((argc == 6 || argc == 9) && !strcmp(argv[1], "--panels-differ")) return panels_differ(argc, argv);
    if (argc == 6 && !strcmp(argv[1], "--differ")) return files_differ(argv);
    if (argc != 3 && argc != 5) {
        fprintf(stderr,
                "usage: %s FILE MIN_COLOURS [WIDTH HEIGHT]\n"
                "       %s --panels-differ FILE GAP MIN_PERCENT MAX_PERCENT [PANELS A B]\n"
                "       %s --differ A B MIN_PERCENT MAX_PERCENT\n",
                argv[0], argv[0], argv[0]);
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
