/*
 * image.c — CPU-side image composition and PNG output.
 */
#include "image.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "localcube/platform.h" /* lc_platform_write_png */

int cr_image_create(cr_image* image, uint32_t width, uint32_t height, uint8_t r, uint8_t g, uint8_t b) {
    image->width = width;
    image->height = height;
    image->pixels = malloc((size_t)width * height * 4);
    if (!image->pixels) {
        fprintf(stderr, "chess_room: out of memory for a %ux%u image\n", width, height);
        return 0;
    }
    for (size_t i = 0; i < (size_t)width * height; ++i) {
        uint8_t* p = image->pixels + 4 * i;
        p[0] = r;
        p[1] = g;
        p[2] = b;
        p[3] = 255;
    }
    return 1;
}

void cr_image_destroy(cr_image* image) {
    free(image->pixels);
    image->pixels = NULL;
}

void cr_image_blit(cr_image* dst, uint32_t x, uint32_t y, const cr_image* src, uint32_t factor) {
    const uint32_t w = src->width / factor, h = src->height / factor, n = factor * factor;
    for (uint32_t j = 0; j < h && y + j < dst->height; ++j) {
        for (uint32_t i = 0; i < w && x + i < dst->width; ++i) {
            uint32_t sum[4] = {0, 0, 0, 0};
            for (uint32_t b = 0; b < factor; ++b)
                for (uint32_t a = 0; a < factor; ++a) {
                    const uint8_t* p = src->pixels + 4 * ((size_t)(j * factor + b) * src->width + i * factor + a);
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                }
            uint8_t* q = dst->pixels + 4 * ((size_t)(y + j) * dst->width + x + i);
            for (int c = 0; c < 4; ++c) q[c] = (uint8_t)((sum[c] + n / 2) / n);
        }
    }
}

void cr_image_zoom(cr_image* dst, uint32_t x, uint32_t y, const cr_image* src, uint32_t sx, uint32_t sy, uint32_t w,
                   uint32_t h, uint32_t factor, uint32_t border) {
    const uint32_t out_w = w * factor + 2 * border, out_h = h * factor + 2 * border;
    for (uint32_t j = 0; j < out_h && y + j < dst->height; ++j) {
        for (uint32_t i = 0; i < out_w && x + i < dst->width; ++i) {
            uint8_t* q = dst->pixels + 4 * ((size_t)(y + j) * dst->width + x + i);
            const int frame = i < border || j < border || i >= out_w - border || j >= out_h - border;
            const uint32_t u = sx + (i - border) / factor, v = sy + (j - border) / factor;
            if (frame || u >= src->width || v >= src->height)
                memset(q, 255, 4);
            else
                memcpy(q, src->pixels + 4 * ((size_t)v * src->width + u), 4);
        }
    }
}

/* 5x7 glyphs, a row of five pixels per character group, top row first. */
static const char glyph_chars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789+-/.=:";
static const char* const glyphs[] = {
    "01110100011000111111100011000110001", "11110100011000111110100011000111110", /* A B */
    "01110100011000010000100001000101110", "11110100011000110001100011000111110", /* C D */
    "11111100001000011110100001000011111", "11111100001000011110100001000010000", /* E F */
    "01110100011000010111100011000101111", "10001100011000111111100011000110001", /* G H */
    "01110001000010000100001000010001110", "00111000100001000010000101001001100", /* I J */
    "10001100101010011000101001001010001", "10000100001000010000100001000011111", /* K L */
    "10001110111010110101100011000110001", "10001100011100110101100111000110001", /* M N */
    "01110100011000110001100011000101110", "11110100011000111110100001000010000", /* O P */
    "01110100011000110001101011001001101", "11110100011000111110101001001010001", /* Q R */
    "01111100001000001110000010000111110", "11111001000010000100001000010000100", /* S T */
    "10001100011000110001100011000101110", "10001100011000110001100010101000100", /* U V */
    "10001100011000110101101011010101010", "10001100010101000100010101000110001", /* W X */
    "10001100010101000100001000010000100", "11111000010001000100010001000011111", /* Y Z */
    "01110100011001110101110011000101110", "00100011000010000100001000010001110", /* 0 1 */
    "01110100010000100010001000100011111", "11111000100010000010000011000101110", /* 2 3 */
    "00010001100101010010111110001000010", "11111100001111000001000011000101110", /* 4 5 */
    "00110010001000011110100011000101110", "11111000010001000100010000100001000", /* 6 7 */
    "01110100011000101110100011000101110", "01110100011000101111000010001001100", /* 8 9 */
    "00000001000010011111001000010000000", "00000000000000011111000000000000000", /* + - */
    "00001000100001000100010000100010000", "00000000000000000000000000110001100", /* / . */
    "00000000001111100000111110000000000", "00000011000110000000011000110000000", /* = : */
};

static void glyph(cr_image* image, uint32_t x, uint32_t y, char c, uint32_t scale, uint8_t value) {
    const char* at = strchr(glyph_chars, c);
    if (c == ' ' || !at) return;
    const char* bits = glyphs[at - glyph_chars];
    for (uint32_t row = 0; row < 7; ++row)
        for (uint32_t col = 0; col < 5; ++col) {
            if (bits[row * 5 + col] != '1') continue;
            for (uint32_t b = 0; b < scale; ++b)
                for (uint32_t a = 0; a < scale; ++a) {
                    const uint32_t px = x + col * scale + a, py = y + row * scale + b;
                    if (px >= image->width || py >= image->height) continue;
                    uint8_t* p = image->pixels + 4 * ((size_t)py * image->width + px);
                    p[0] = p[1] = p[2] = value;
                }
        }
}

void cr_image_label(cr_image* image, uint32_t x, uint32_t y, const char* text, uint32_t scale) {
    for (int pass = 0; pass < 2; ++pass) { /* the shadow first, then the white on top */
        const uint32_t offset = pass ? 0 : scale;
        for (uint32_t i = 0; text[i]; ++i)
            glyph(image, x + offset + i * 6 * scale, y + offset, text[i], scale, pass ? 255 : 20);
    }
}

int cr_image_write(const cr_image* image, const char* path) {
    if (!lc_platform_write_png(path, image->width, image->height, image->pixels)) {
        fprintf(stderr, "chess_room: could not write %s\n", path);
        return 0;
    }
    return 1;
}

int cr_make_directories(const char* path) {
    char partial[1024];
    const size_t len = strlen(path);
    if (len >= sizeof partial) {
        fprintf(stderr, "chess_room: path too long: %s\n", path);
        return 0;
    }
    for (size_t i = 1; i <= len; ++i) {
        if (path[i] != '/' && path[i] != '\0') continue;
        memcpy(partial, path, i);
        partial[i] = '\0';
        if (mkdir(partial, 0755) != 0 && errno != EEXIST) {
            fprintf(stderr, "chess_room: cannot make %s: %s\n", partial, strerror(errno));
            return 0;
        }
    }
    return 1;
}
