/*
 * cli.h — the command line of every example, one parser for all: a table
 * of options, parsed by getopt_long, and the usage text printed from the
 * same table, so an option and its help are never out of step.
 *
 *   const ex_option options[] = {
 *       {.name = "size", .value_name = "N", .help = "face size (default 256)",
 *        .parse = ex_parse_uint, .target = &size, .min = 1, .max = 4096},
 *       {.name = "out", .value_name = "DIR", .help = "where the files go",
 *        .parse = ex_parse_string, .target = &out_dir},
 *   };
 *   switch (ex_parse_options(argc, argv, "Bakes a probe.", options, EX_COUNT(options))) { ... }
 *
 * --help (and -h) is always there: the usage on stdout, exit status 0.
 */
#ifndef EXAMPLES_COMMON_CLI_H
#define EXAMPLES_COMMON_CLI_H

#include <stdint.h>
#include <stdio.h>

struct ex_option;

/* Stores values[0] (or, for an option taking several, values[0..values-1];
 * NULL for a flag) into option->target; 0 for a bad value. */
typedef int (*ex_parse_fn)(const char* const* values, const struct ex_option* option);

typedef struct ex_option {
    const char* name;       /* given as --name */
    const char* value_name; /* its value(s) in the usage, e.g. "N" or "PX NX PY NY PZ NZ" */
    const char* help;       /* the usage text; a '\n' starts a continuation line */
    ex_parse_fn parse;
    void* target;  /* what parse writes */
    long min, max; /* ex_parse_uint's range; unused by the others */
    int values;    /* how many words follow --name; 0 = 1 */
} ex_option;

#define EX_COUNT(array) ((int)(sizeof(array) / sizeof((array)[0])))

/* The --backend option every example takes, writing an lc_platform_backend. */
#define EX_BACKEND_OPTION(backend)                                         \
    {                                                                      \
        .name = "backend", .value_name = "NAME",                           \
        .help =                                                            \
            "auto, egl-surfaceless, egl-device or osmesa (default auto:\n" \
            "LC_PLATFORM if set, else the first that starts)",             \
        .parse = ex_parse_backend, .target = (backend)                     \
    }

/* Parses argv[1..] by `options`. Returns 0 to run; 1 after printing the
 * usage to stdout for --help (exit with 0); 2 after printing what was wrong
 * and the usage to stderr (exit with 2). `about` is the usage's paragraph
 * under its first line (NULL: none). */
int ex_parse_options(int argc, char** argv, const char* about, const ex_option* options, int count);

/* The usage, as --help prints it. */
void ex_print_usage(const char* program, const char* about, const ex_option* options, int count, FILE* to);

/* Parsers for ex_option.parse. */
int ex_parse_flag(const char* const* values, const ex_option* option);    /* int target set to 1; no value_name */
int ex_parse_string(const char* const* values, const ex_option* option);  /* const char* target, any text */
int ex_parse_strings(const char* const* values, const ex_option* option); /* const char* target[values] */
int ex_parse_uint(const char* const* values, const ex_option* option);    /* uint32_t, min..max, decimal */
int ex_parse_backend(const char* const* values, const ex_option* option); /* lc_platform_backend's names */

#endif
