/*
 * image.h — RGBA8 images on the CPU: composing the contact sheet and the
 * comparisons (downscaled blits, text labels) and writing PNG files.
 */
#ifndef CHESS_ROOM_IMAGE_H
#define CHESS_ROOM_IMAGE_H

#include <stdint.h>

typedef struct cr_image {
    uint32_t width, height;
    uint8_t* pixels; /* RGBA8, top row first */
} cr_image;

/* Allocates a width x height image filled with (r, g, b); 0 when out of memory. */
int cr_image_create(cr_image* image, uint32_t width, uint32_t height, uint8_t r, uint8_t g, uint8_t b);
void cr_image_destroy(cr_image* image);

/* Copies `src`, shrunk by an integer `factor` (box filter), with its top
 * left at (x, y) of `dst`; whatever falls outside is clipped. */
void cr_image_blit(cr_image* dst, uint32_t x, uint32_t y, const cr_image* src, uint32_t factor);

/* Copies the w x h region of `src` at (sx, sy), enlarged by an integer
 * `factor` (each pixel a factor x factor block), inside a `border` pixels
 * wide white frame whose top left is at (x, y) of `dst`; clipped. */
void cr_image_zoom(cr_image* dst, uint32_t x, uint32_t y, const cr_image* src, uint32_t sx, uint32_t sy, uint32_t w,
                   uint32_t h, uint32_t factor, uint32_t border);

/* Writes `text` (capitals, digits, space and + - / . = :) in white with a
 * dark shadow, 5x7 pixel glyphs scaled by `scale`, top left at (x, y). */
void cr_image_label(cr_image* image, uint32_t x, uint32_t y, const char* text, uint32_t scale);

/* Writes a PNG; returns 1, or 0 after printing why not. */
int cr_image_write(const cr_image* image, const char* path);

/* mkdir -p; returns 1, or 0 after printing why not. */
int cr_make_directories(const char* path);

#endif
