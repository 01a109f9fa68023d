/*
 * cli.c — ex_parse_options: the examples' one option parser (cli.h).
 */
#define _GNU_SOURCE /* getopt_long, also under a strict -std=c99 */

#include "cli.h"

#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "localcube/platform.h"

enum { EX_MAX_OPTIONS = 32, EX_HELP = 'h' };

static int value_count(const ex_option* o) { return o->values > 0 ? o->values : 1; }

void ex_print_usage(const char* program, const char* about, const ex_option* options, int count, FILE* to) {
    fprintf(to, "usage: %s [options]\n\n", program);
    if (about) fprintf(to, "%s\n\n", about);
    for (int i = 0; i <= count; ++i) {
        const ex_option help = {.name = "help", .help = "this text"};
        const ex_option* o = i < count ? &options[i] : &help;
        char head[64];
        snprintf(head, sizeof head, "--%s%s%s", o->name, o->value_name ? " " : "", o->value_name ? o->value_name : "");
        /* The help column is 22 wide; a longer head takes a line of its own. */
        const int own_line = strlen(head) > 19;
        fprintf(to, "  %-19s%s", head, own_line ? "\n" : " ");
        const char* line = o->help;
        for (int first = !own_line; line && *line; first = 0) {
            const char* end = strchr(line, '\n');
            const int len = end ? (int)(end - line) : (int)strlen(line);
            fprintf(to, "%*s%.*s\n", first ? 0 : 22, "", len, line);
            line = end ? end + 1 : NULL;
        }
    }
}

static int fail(const char* program, const char* about, const ex_option* options, int count) {
    ex_print_usage(program, about, options, count, stderr);
    return 2;
}

int ex_parse_options(int argc, char** argv, const char* about, const ex_option* options, int count) {
    const char* program = argc > 0 ? argv[0] : "example";
    struct option table[EX_MAX_OPTIONS + 2];
    if (count > EX_MAX_OPTIONS) {
        fprintf(stderr, "%s: %d options, at most %d\n", program, count, EX_MAX_OPTIONS);
        return 2;
    }
    for (int i = 0; i < count; ++i)
        table[i] =
            (struct option){options[i].name, options[i].value_name ? required_argument : no_argument, NULL, 256 + i};
    table[count] = (struct option){"help", no_argument, NULL, EX_HELP};
    table[count + 1] = (struct option){NULL, 0, NULL, 0};
    optind = 1;
    opterr = 0; /* the messages below name the option as the user wrote it */
    for (;;) {
        const int previous = optind;
        /* '+': stop at the first word that is not an option, reported below,
         * so the words an option of several values takes are its own. */
        const int c = getopt_long(argc, argv, "+:h", table, NULL);
        if (c == -1) break;
        const char* given = previous < argc ? argv[previous] : "?";
        if (c == EX_HELP) {
            ex_print_usage(program, about, options, count, stdout);
            return 1;
        }
        if (c == '?' || c == ':') {
            fprintf(stderr, "%s: %s: %s\n", program, c == ':' ? "missing value for" : "unknown option", given);
            return fail(program, about, options, count);
        }
        const ex_option* o = &options[c - 256];
        if (!o->value_name) {
            if (!o->parse(NULL, o)) return fail(program, about, options, count);
            continue;
        }
        /* optarg is the first value; the rest follow it in argv. */
        const char* values[8] = {optarg};
        const int n = value_count(o);
        if (n > 8 || optind + n - 1 > argc) {
            fprintf(stderr, "%s: --%s takes %d values: %s\n", program, o->name, n, o->value_name);
            return fail(program, about, options, count);
        }
        for (int k = 1; k < n; ++k) values[k] = argv[optind++];
        if (!o->parse(values, o)) {
            fprintf(stderr, "%s: bad value for --%s: %s\n", program, o->name, optarg);
            return fail(program, about, options, count);
        }
    }
    if (optind < argc) {
        fprintf(stderr, "%s: unexpected argument: %s\n", program, argv[optind]);
        return fail(program, about, options, count);
    }
    return 0;
}

int ex_parse_flag(const char* const* values, const ex_option* option) {
    (void)values;
    *(int*)option->target = 1;
    return 1;
}

int ex_parse_string(const char* const* values, const ex_option* option) {
    *(const char**)option->target = values[0];
    return 1;
}

int ex_parse_strings(const char* const* values, const ex_option* option) {
    const char** out = (const char**)option->target;
    for (int k = 0; k < value_count(option); ++k) out[k] = values[k];
    return 1;
}

int ex_parse_uint(const char* const* values, const ex_option* option) {
    char* end;
    const long v = strtol(values[0], &end, 10);
    if (end == values[0] || *end || v < option->min || v > option->max) return 0;
    *(uint32_t*)option->target = (uint32_t)v;
    return 1;
}

int ex_parse_backend(const char* const* values, const ex_option* option) {
    return lc_platform_backend_from_name(values[0], (lc_platform_backend*)option->target);
}
