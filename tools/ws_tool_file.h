/*
 * ws_tool_file.h -- shared by the command-line tools (not the library):
 * the temporary-file naming of the library's writers, for the tools' own
 * outputs.  Included once per tool; needs <errno.h> and <stdio.h>.
 */
#ifndef WS_TOOL_FILE_H
#define WS_TOOL_FILE_H

/* "<base>.tmp", or the first of "<base>.1.tmp" .. "<base>.99.tmp" that
 * does not exist, created exclusively (fopen "wx": O_EXCL), so a file of
 * the user's by that name is never opened, truncated or removed; the
 * library's writers use the same scheme.  name receives the name. */
static FILE *create_excl(const char *base, char *name, size_t cap)
{
    int k;
    for (k = 0; k < 100; k++) {
        FILE *fp;
        if (k == 0)
            snprintf(name, cap, "%s.tmp", base);
        else
            snprintf(name, cap, "%s.%d.tmp", base, k);
        errno = 0;
        if ((fp = fopen(name, "wx")) != NULL)
            return fp;
        if (errno != EEXIST)
            return NULL;
    }
    errno = EEXIST;
    return NULL;
}

#endif
