/*
 * ws_tool_file.h -- shared by the command-line tools (not the library):
 * the temporary-file naming of the library's writers, for the tools' own
 * outputs.  Included once per tool, after WS_TOOL_NAME (the message
 * prefix) is defined; needs <errno.h>, <stdio.h> and <sys/stat.h>
 * (POSIX).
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
    struct stat sb;
    /* the rename at the end would replace a device node, FIFO or socket
     * at base with a regular file (the library's writers refuse too) */
    if (lstat(base, &sb) == 0 && !S_ISREG(sb.st_mode) &&
        !S_ISLNK(sb.st_mode) && !S_ISDIR(sb.st_mode)) {
        fprintf(stderr, "%s: %s is a device, FIFO or socket, not a "
                "regular file: not replaced\n", WS_TOOL_NAME, base);
        snprintf(name, cap, "%s", base);
        errno = EPERM;
        return NULL;
    }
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
