/* Recorded measurement files as named channels (see chanfile.h). */
#include "chanfile.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "infile.h"

char *chanfile_strndup(const char *s, size_t len)
{
    char *p = malloc(len + 1);

    if (p == NULL)
        return NULL;
    memcpy(p, s, len);
    p[len] = '\0';
    return p;
}

/* 1 when the len bytes of s are valid UTF-8. */
static int is_utf8(const unsigned char *s, size_t len)
{
    size_t i = 0;

    while (i < len) {
        int n = s[i] < 0x80 ? 0 : (s[i] & 0xE0) == 0xC0 ? 1 : (s[i] & 0xF0) == 0xE0 ? 2
                                : (s[i] & 0xF8) == 0xF0 ? 3 : -1;
        int k;
        if (n < 0 || (n == 1 && s[i] < 0xC2) || len - i <= (size_t)n)
            return n == 0;
        for (k = 1; k <= n; k++)
            if ((s[i + k] & 0xC0) != 0x80)
                return 0;
        i += (size_t)n + 1;
    }
    return 1;
}

char *chanfile_text(const char *s, size_t len)
{
    const unsigned char *u = (const unsigned char *)s;
    char *p, *q;
    size_t i;

    if (is_utf8(u, len))
        return chanfile_strndup(s, len);
    p = q = malloc(2 * len + 1);
    if (p == NULL)
        return NULL;
    for (i = 0; i < len; i++) { /* Latin-1 (Windows-1252's letters) to UTF-8 */
        if (u[i] < 0x80) {
            *q++ = (char)u[i];
        } else {
            *q++ = (char)(0xC0 | (u[i] >> 6));
            *q++ = (char)(0x80 | (u[i] & 0x3F));
        }
    }
    *q = '\0';
    return p;
}

struct chanfile *chanfile_alloc(const char *name, const char *format)
{
    struct chanfile *f = calloc(1, sizeof *f);

    if (f == NULL)
        return NULL;
    snprintf(f->file, sizeof f->file, "%s", name);
    f->format = format;
    return f;
}

void chanfile_free(struct chanfile *f)
{
    size_t i;

    if (f == NULL)
        return;
    for (i = 0; i < f->nch; i++) {
        free(f->ch[i].name);
        free(f->ch[i].group);
        free(f->ch[i].unit);
        free(f->ch[i].y);
        free(f->ch[i].x);
    }
    for (i = 0; i < f->ngroups; i++)
        free(f->groups[i]);
    free(f->groups);
    free(f->ch);
    free(f);
}

struct chanfile_chan *chanfile_find(const struct chanfile *f, const char *group, const char *name)
{
    size_t i;

    for (i = 0; i < f->nch; i++)
        if (strcmp(f->ch[i].name, name) == 0 &&
            (group == NULL || group[0] == '\0' || strcmp(f->ch[i].group, group) == 0))
            return &f->ch[i];
    return NULL;
}

long chanfile_group(struct chanfile *f, const char *name, size_t len)
{
    char **g;
    size_t i;

    for (i = 0; i < f->ngroups; i++)
        if (strlen(f->groups[i]) == len && memcmp(f->groups[i], name, len) == 0)
            return (long)i;
    if (f->ngroups == CHANFILE_MAX_CHANNELS)
        return -1;
    g = realloc(f->groups, (f->ngroups + 1) * sizeof *g);
    if (g == NULL)
        return -1;
    f->groups = g;
    if ((g[f->ngroups] = chanfile_text(name, len)) == NULL)
        return -1;
    return (long)f->ngroups++;
}

struct chanfile_chan *chanfile_add(struct chanfile *f, const char *group, const char *name,
                                   const char *unit)
{
    struct chanfile_chan *ch, *c;

    if (f->nch == CHANFILE_MAX_CHANNELS)
        return NULL;
    ch = realloc(f->ch, (f->nch + 1) * sizeof *ch);
    if (ch == NULL)
        return NULL;
    f->ch = ch;
    c = &ch[f->nch];
    memset(c, 0, sizeof *c);
    c->name = chanfile_text(name, strlen(name));
    c->group = chanfile_text(group, strlen(group));
    c->unit = chanfile_text(unit, strlen(unit));
    c->t0 = 0.0;
    c->dt = NAN;
    c->numeric = 1;
    f->nch++;
    if (c->name == NULL || c->group == NULL || c->unit == NULL)
        return NULL; /* freed with the file */
    return c;
}

int chanfile_reserve(struct chanfile *f, struct chanfile_chan *ch, size_t n, int with_x)
{
    size_t cap;

    if (n > CHANFILE_MAX_VALUES - f->nvalues)
        return 1;
    if (ch->n + n <= ch->cap && (!with_x || ch->x != NULL))
        return 0;
    cap = ch->cap;
    while (cap < ch->n + n)
        cap = cap < 64 ? 64 : 2 * cap;
    {
        double *y = realloc(ch->y, cap * sizeof *y);
        if (y == NULL)
            return -1;
        ch->y = y;
    }
    if (with_x || ch->x != NULL) {
        double *x = realloc(ch->x, cap * sizeof *x);
        if (x == NULL)
            return -1;
        ch->x = x;
    }
    ch->cap = cap;
    return 0;
}

double chanfile_time(const struct chanfile_chan *ch, size_t i)
{
    if (ch->x != NULL)
        return ch->x[i];
    return isnan(ch->dt) ? NAN : ch->t0 + (double)i * ch->dt;
}
