/* The to-scale side elevation of the lab rig (thesis ch. 3.3, Appendix A), with cairo and pango. */
#include "config.h"

#include "layout.h"

#include <cairo.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <string.h>

#include "page.h"
#include "plot.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Rig geometry not given by the design (m): chosen here, named, and drawn to scale. */
#define LAYOUT_HPIPE_LEN 2.0        /* horizontal pipe, part 3 */
#define LAYOUT_TRANSITION_R 2.0     /* transition radius when the bend is straight */
#define LAYOUT_TRANSITION_RMAX 12.0 /* largest transition radius drawn */
#define LAYOUT_PULLEY_R 0.15        /* pulley radius, parts 5 and 8 */
#define LAYOUT_PULLEY_ABOVE 1.0     /* scaffold pulley above the bent pipe's top */
#define LAYOUT_FLOOR_BELOW 1.6      /* floor below the horizontal pipe's axis */
#define LAYOUT_WINCH_DX 2.6         /* winch left of the upper wireline's descent */
#define LAYOUT_CW_PULLEY_DX 0.6     /* counterweight pulley right of the horizontal pipe */
#define LAYOUT_RHO_STEEL 7850.0     /* kg/m^3, to size the counterweight block */
#define LAYOUT_SAMPLES 240          /* points along the bent pipe's centre line */
/* Standard drawing scales, 1:N, tried from the largest picture down. */
static const double scales[] = {20, 25, 50, 75, 100, 125, 150, 200, 250, 300, 400, 500, 1000};
/* Sheet layout (pt): margin, width of the parts column, balloon radius, type sizes. */
#define SHEET_MARGIN 24.0
#define SHEET_COLUMN 232.0
#define SHEET_GAP 12.0
#define BALLOON_R 6.0
#define TEXT_PT 7.0
#define SMALL_PT 6.2
#define TITLE_PT 10.0
/* Points per metre at 1:1 (1 m = 1000 mm = 1000 / 25.4 in = 72000 / 25.4 pt). */
#define PT_PER_M (72000.0 / 25.4)

/* Part numbers of thesis chapter 3.3. */
enum {
    P_BENT = 1,
    P_TRANSITION,
    P_HORIZONTAL,
    P_CHAIN,
    P_PULLEY,
    P_GAUGE,
    P_LOADCELL,
    P_SURFACE_PULLEY,
    P_WIRELINE,
    P_FLUID,
    P_MASS,
    P_FLOWMETER,
    P_SEPARATOR,
    P_MUDTANK,
    P_CUTTINGS,
    P_PUMP,
    P_WINCH,
    P_SCAFFOLD_PIPE,
    P_SCAFFOLD_MASS,
    P_TEE
};

/* The geometry of the rig in metres: x to the right, z downward (depth). */
struct geom {
    size_t n;
    const double *md, *inc;
    double *X, *Z;       /* bent pipe stations */
    double L;            /* bent pipe length */
    double xe, ze, ince; /* bottom end of the bent pipe */
    double rt, lt;       /* transition radius and length */
    double xt, zt;       /* end of the transition (start of the horizontal pipe) */
    double xh;           /* end of the horizontal pipe */
    double zfloor;
    double up_x, up_z;      /* scaffold pulley centre */
    double fl_x, fl_z;      /* surface pulley centre */
    double winch_x;         /* winch centre x */
    double cw_x, cw_z;      /* counterweight pulley centre */
    double cw_side, cw_top; /* counterweight block */
    double xmin, xmax, zmin, zmax;
};

/* The page transform: metres to points. */
struct view {
    double s;      /* pt per m on paper */
    double ox, oy; /* page position of (xmin, zmin) */
    double xmin, zmin;
};

/* Page x of rig x. */
static double PX(const struct view *v, double x)
{
    return v->ox + (x - v->xmin) * v->s;
}

/* Page y of rig depth z. */
static double PY(const struct view *v, double z)
{
    return v->oy + (z - v->zmin) * v->s;
}

/* Displacement along a 2D arc with inclination linear from i1 to i2 over len (exact). */
static void arc_step(double i1, double i2, double len, double *dx, double *dz)
{
    double di = i2 - i1;

    if (fabs(di) < 1e-9) {
        *dx = len * sin(0.5 * (i1 + i2));
        *dz = len * cos(0.5 * (i1 + i2));
    } else {
        /* integral of (sin i, cos i) ds with i linear in s */
        *dx = len * (cos(i1) - cos(i2)) / di;
        *dz = len * (sin(i2) - sin(i1)) / di;
    }
}

/* Position and inclination at path distance s along bend + transition + horizontal pipe. */
static void path_at(const struct geom *g, double s, double *x, double *z, double *inc)
{
    double dx, dz;
    size_t i;

    if (s <= 0) {
        *x = 0, *z = 0, *inc = g->n ? g->inc[0] : 0;
        /* above the top: straight up along the top inclination */
        *x = s * sin(*inc), *z = s * cos(*inc);
        return;
    }
    if (s <= g->L && g->n >= 2) {
        for (i = 0; i + 2 < g->n && g->md[i + 1] < s; i++)
            ;
        {
            double l = g->md[i + 1] - g->md[i], t = l > 0 ? (s - g->md[i]) / l : 0;
            double ia = g->inc[i], ib = g->inc[i] + t * (g->inc[i + 1] - g->inc[i]);
            arc_step(ia, ib, s - g->md[i], &dx, &dz);
            *x = g->X[i] + dx, *z = g->Z[i] + dz, *inc = ib;
        }
        return;
    }
    s -= g->L;
    if (s <= g->lt) {
        double ib = g->ince + (g->lt > 0 ? s / g->lt : 0) * (M_PI / 2 - g->ince);
        arc_step(g->ince, ib, s, &dx, &dz);
        *x = g->xe + dx, *z = g->ze + dz, *inc = ib;
        return;
    }
    s -= g->lt;
    *x = g->xt + s, *z = g->zt, *inc = M_PI / 2;
}

/* Build the rig geometry from the input; X and Z have in->n entries. */
static void geom_build(struct geom *g, const struct layout_input *in, double *X, double *Z)
{
    size_t i;
    double dx, dz, inc;

    memset(g, 0, sizeof *g);
    g->n = in->n;
    g->md = in->md;
    g->inc = in->inc;
    g->X = X;
    g->Z = Z;
    if (in->n >= 1) {
        X[0] = Z[0] = 0;
    }
    for (i = 1; i < in->n; i++) {
        arc_step(in->inc[i - 1], in->inc[i], in->md[i] - in->md[i - 1], &dx, &dz);
        X[i] = X[i - 1] + dx;
        Z[i] = Z[i - 1] + dz;
    }
    g->L = in->n ? in->md[in->n - 1] - in->md[0] : 0;
    g->xe = in->n ? X[in->n - 1] : 0;
    g->ze = in->n ? Z[in->n - 1] : 0;
    g->ince = in->n ? in->inc[in->n - 1] : 0;
    /* Part 2 turns the bend's end inclination to horizontal at the bend's radius. */
    g->rt = isfinite(in->bend_radius) && in->bend_radius > 0
                ? fmin(in->bend_radius, LAYOUT_TRANSITION_RMAX)
                : LAYOUT_TRANSITION_R;
    g->lt = g->ince < M_PI / 2 ? g->rt * (M_PI / 2 - g->ince) : 0;
    inc = g->ince < M_PI / 2 ? M_PI / 2 : g->ince;
    arc_step(g->ince, inc, g->lt, &dx, &dz);
    g->xt = g->xe + dx;
    g->zt = g->ze + dz;
    g->xh = g->xt + LAYOUT_HPIPE_LEN;
    g->zfloor = fmax(g->zt, g->ze) + LAYOUT_FLOOR_BELOW;
    /* The upper wireline leaves the top along its inclination, over the scaffold pulley. */
    g->up_x = -LAYOUT_PULLEY_R;
    g->up_z = -LAYOUT_PULLEY_ABOVE;
    g->fl_x = g->up_x - 2 * LAYOUT_PULLEY_R; /* its right side under the descent */
    g->fl_z = g->zfloor - 2 * LAYOUT_PULLEY_R;
    g->winch_x = g->fl_x - LAYOUT_WINCH_DX;
    /* The lower wireline leaves the horizontal pipe over the counterweight pulley. */
    g->cw_x = g->xh + LAYOUT_CW_PULLEY_DX;
    g->cw_z = g->zt + LAYOUT_PULLEY_R;
    g->cw_side = cbrt(fmax(in->counterweight, 1.0) / LAYOUT_RHO_STEEL);
    g->cw_top = g->zfloor - 0.35 - g->cw_side;
    g->xmin = g->winch_x - 0.7;
    g->xmax = g->cw_x + LAYOUT_PULLEY_R + 0.8;
    g->zmin = g->up_z - LAYOUT_PULLEY_R - 0.5;
    g->zmax = g->zfloor + 0.9; /* room for the dimension line */
}

/* Set a pango font (absolute size in pt). */
static void set_font(PangoLayout *l, double pt, int bold)
{
    PangoFontDescription *fd = pango_font_description_from_string(PAGE_FONT);

    pango_font_description_set_absolute_size(fd, pt * PANGO_SCALE);
    if (bold)
        pango_font_description_set_weight(fd, PANGO_WEIGHT_BOLD);
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
}

/* Logical size of markup at the layout's font and width. */
static void markup_size(PangoLayout *l, const char *markup, double *w, double *h)
{
    PangoRectangle log;

    pango_layout_set_markup(l, markup, -1);
    pango_layout_get_extents(l, NULL, &log);
    *w = (double)log.width / PANGO_SCALE;
    *h = (double)log.height / PANGO_SCALE;
}

/* Show markup with its box's anchor (ax, ay fractions) at (x, y); returns its height. */
static double show(cairo_t *cr, PangoLayout *l, const char *markup, double x, double y, double ax,
                   double ay)
{
    double w, h;

    markup_size(l, markup, &w, &h);
    cairo_move_to(cr, x - ax * w, y - ay * h);
    pango_cairo_update_layout(cr, l);
    pango_cairo_show_layout(cr, l);
    cairo_new_path(cr);
    return h;
}

/* Record the current path's flattened segments with the placer, then stroke it. */
static void stroke_rec(cairo_t *cr, struct plot_placer *pl)
{
    cairo_path_t *p = cairo_copy_path_flat(cr);
    double cx = 0, cy = 0, sx = 0, sy = 0;
    int i;

    for (i = 0; p && i < p->num_data; i += p->data[i].header.length) {
        cairo_path_data_t *d = &p->data[i];
        switch (d->header.type) {
        case CAIRO_PATH_MOVE_TO:
            cx = sx = d[1].point.x, cy = sy = d[1].point.y;
            break;
        case CAIRO_PATH_LINE_TO:
            plot_placer_seg(pl, cx, cy, d[1].point.x, d[1].point.y);
            cx = d[1].point.x, cy = d[1].point.y;
            break;
        case CAIRO_PATH_CLOSE_PATH:
            plot_placer_seg(pl, cx, cy, sx, sy);
            cx = sx, cy = sy;
            break;
        default:
            break;
        }
    }
    cairo_path_destroy(p);
    cairo_stroke(cr);
}

/* Add a filled box (page units) to the placer as its four edges and diagonals. */
static void rec_box(struct plot_placer *pl, double x0, double y0, double x1, double y1)
{
    struct plot_rect r = {fmin(x0, x1), fmin(y0, y1), fmax(x0, x1), fmax(y0, y1)};

    plot_placer_box(pl, r);
}

/* Trace the pipe centre line from path distance s0 to s1 as a cairo path. */
static void trace(cairo_t *cr, const struct view *v, const struct geom *g, double s0, double s1)
{
    int k, nk = LAYOUT_SAMPLES;
    double x, z, inc;

    for (k = 0; k <= nk; k++) {
        path_at(g, s0 + (s1 - s0) * k / nk, &x, &z, &inc);
        if (k == 0)
            cairo_move_to(cr, PX(v, x), PY(v, z));
        else
            cairo_line_to(cr, PX(v, x), PY(v, z));
    }
}

/* A zigzag spring between page points a and b. */
static void spring(cairo_t *cr, double ax, double ay, double bx, double by, double amp)
{
    double dx = bx - ax, dy = by - ay, len = hypot(dx, dy), nx, ny;
    int k, nz = 6;

    if (len <= 0)
        return;
    nx = -dy / len * amp, ny = dx / len * amp;
    cairo_move_to(cr, ax, ay);
    for (k = 1; k < 2 * nz; k++) {
        double t = (double)k / (2 * nz), sgn = k % 2 ? 1 : -1;
        cairo_line_to(cr, ax + dx * t + sgn * nx, ay + dy * t + sgn * ny);
    }
    cairo_line_to(cr, bx, by);
}

/* Draw the chain with its blocks shifted up by shift (m of lab MD); dashed outlines when ghost. */
static void draw_chain(cairo_t *cr, const struct view *v, const struct geom *g,
                       const struct layout_input *in, double shift, int ghost,
                       struct plot_placer *pl)
{
    static const double dash[] = {2.0, 1.5};
    double w = fmax(in->chain_od * v->s, 1.2), prevx = 0, prevy = 0;
    int i, first = 1;
    /* Blocks top first, whatever order the input has. */
    int up = in->nblock > 1 && in->block[0].top > in->block[1].top;

    for (i = 0; i < in->nblock; i++) {
        const struct layout_block *b = &in->block[up ? in->nblock - 1 - i : i];
        double x0, z0, x1, z1, inc, ax, ay, bx, by, len, ux, uy;
        path_at(g, b->top - shift, &x0, &z0, &inc);
        path_at(g, b->bottom - shift, &x1, &z1, &inc);
        ax = PX(v, x0), ay = PY(v, z0), bx = PX(v, x1), by = PY(v, z1);
        if (!first) {
            cairo_set_line_width(cr, 0.35);
            cairo_set_dash(cr, ghost ? dash : NULL, ghost ? 2 : 0, 0);
            cairo_set_source_rgb(cr, ghost ? 0.35 : 0.1, 0.35, ghost ? 0.35 : 0.1);
            spring(cr, prevx, prevy, ax, ay, w * 0.9);
            cairo_stroke(cr);
        }
        first = 0;
        prevx = bx, prevy = by;
        /* A straight rigid block: a rectangle along its chord, chain OD wide. */
        len = hypot(bx - ax, by - ay);
        if (len <= 0)
            continue;
        ux = (bx - ax) / len * w / 2, uy = (by - ay) / len * w / 2;
        cairo_move_to(cr, ax - uy, ay + ux);
        cairo_line_to(cr, bx - uy, by + ux);
        cairo_line_to(cr, bx + uy, by - ux);
        cairo_line_to(cr, ax + uy, ay - ux);
        cairo_close_path(cr);
        if (ghost) {
            cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
            cairo_set_line_width(cr, 0.45);
            cairo_set_dash(cr, dash, 2, 0);
            cairo_stroke(cr);
        } else {
            cairo_set_source_rgb(cr, 0.70, 0.12, 0.10);
            cairo_fill(cr);
            rec_box(pl, fmin(ax, bx) - w, fmin(ay, by) - w, fmax(ax, bx) + w, fmax(ay, by) + w);
        }
    }
    cairo_set_dash(cr, NULL, 0, 0);
}

/* A scaffold frame: two legs, a top beam, and cross braces (light, behind the rig). */
static void scaffold(cairo_t *cr, const struct view *v, double x0, double x1, double ztop,
                     double zbot, struct plot_placer *pl)
{
    int k, bays = (int)fmax(1, floor((x1 - x0) / 1.5));
    double bw = (x1 - x0) / bays;

    cairo_set_source_rgb(cr, 0.62, 0.66, 0.72);
    cairo_set_line_width(cr, 1.1);
    cairo_move_to(cr, PX(v, x0), PY(v, zbot));
    cairo_line_to(cr, PX(v, x0), PY(v, ztop));
    cairo_line_to(cr, PX(v, x1), PY(v, ztop));
    cairo_line_to(cr, PX(v, x1), PY(v, zbot));
    stroke_rec(cr, pl);
    cairo_set_line_width(cr, 0.4);
    for (k = 0; k < bays; k++) {
        cairo_move_to(cr, PX(v, x0 + k * bw), PY(v, ztop));
        cairo_line_to(cr, PX(v, x0 + (k + 1) * bw), PY(v, ztop + 0.35));
        cairo_move_to(cr, PX(v, x0 + k * bw), PY(v, ztop + 0.35));
        cairo_line_to(cr, PX(v, x0 + (k + 1) * bw), PY(v, ztop + 0.35));
    }
    cairo_stroke(cr);
}

/* A small instrument box (load cell, gauge) centred on page point (x, y). */
static void instrument(cairo_t *cr, double x, double y, double w, double h, double r, double g,
                       double b, struct plot_placer *pl)
{
    cairo_rectangle(cr, x - w / 2, y - h / 2, w, h);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    rec_box(pl, x - w / 2, y - h / 2, x + w / 2, y + h / 2);
}

/* A labelled equipment box (rig x0..x1, depth z0..z1) with its name inside. */
static void equipment(cairo_t *cr, PangoLayout *l, const struct view *v, double x0, double z0,
                      double x1, double z1, const char *name, struct plot_placer *pl)
{
    double w, h;

    cairo_rectangle(cr, PX(v, x0), PY(v, z0), (x1 - x0) * v->s, (z1 - z0) * v->s);
    cairo_set_source_rgb(cr, 0.93, 0.93, 0.88);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    rec_box(pl, PX(v, x0), PY(v, z0), PX(v, x1), PY(v, z1));
    set_font(l, SMALL_PT - 0.8, 0);
    pango_layout_set_width(l, -1);
    markup_size(l, name, &w, &h);
    if (w < (x1 - x0) * v->s - 2 && h < (z1 - z0) * v->s)
        show(cr, l, name, PX(v, (x0 + x1) / 2), PY(v, (z0 + z1) / 2), 0.5, 0.5);
}

/* A dimension line between page points with arrows and its value text above it. */
static void dimension(cairo_t *cr, PangoLayout *l, double x0, double y0, double x1, double y1,
                      const char *text, int vertical, struct plot_placer *pl)
{
    double a = 3.5, w, h;

    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 0.4);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    stroke_rec(cr, pl);
    if (vertical) {
        cairo_move_to(cr, x0, y0), cairo_line_to(cr, x0 - a / 2, y0 + a),
            cairo_line_to(cr, x0 + a / 2, y0 + a), cairo_close_path(cr);
        cairo_move_to(cr, x1, y1), cairo_line_to(cr, x1 - a / 2, y1 - a),
            cairo_line_to(cr, x1 + a / 2, y1 - a), cairo_close_path(cr);
    } else {
        cairo_move_to(cr, x0, y0), cairo_line_to(cr, x0 + a, y0 - a / 2),
            cairo_line_to(cr, x0 + a, y0 + a / 2), cairo_close_path(cr);
        cairo_move_to(cr, x1, y1), cairo_line_to(cr, x1 - a, y1 - a / 2),
            cairo_line_to(cr, x1 - a, y1 + a / 2), cairo_close_path(cr);
    }
    cairo_fill(cr);
    set_font(l, SMALL_PT, 0);
    pango_layout_set_width(l, -1);
    markup_size(l, text, &w, &h);
    if (vertical) {
        double cx = x0 - 2 - h, cy = (y0 + y1) / 2;
        cairo_save(cr);
        cairo_translate(cr, cx, cy + w / 2);
        cairo_rotate(cr, -M_PI / 2);
        show(cr, l, text, 0, 0, 0, 0);
        cairo_restore(cr);
        rec_box(pl, cx, cy - w / 2, cx + h, cy + w / 2);
    } else {
        double cx = (x0 + x1) / 2, cy = y0 - 1.5;
        cairo_rectangle(cr, cx - w / 2 - 1, cy - h, w + 2, h);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        show(cr, l, text, cx, cy, 0.5, 1);
        rec_box(pl, cx - w / 2, cy - h, cx + w / 2, cy);
    }
}

/* Draw numbered balloon n near page anchor (ax, ay), placed in free space. */
static void balloon(cairo_t *cr, PangoLayout *l, struct plot_placer *pl, int n, double ax,
                    double ay)
{
    struct plot_rect r;
    double side = 2 * BALLOON_R + 3, cx, cy, dx, dy, d;
    char buf[8];

    plot_placer_place(pl, ax, ay, side, side, &r);
    cx = (r.x0 + r.x1) / 2, cy = (r.y0 + r.y1) / 2;
    dx = ax - cx, dy = ay - cy, d = hypot(dx, dy);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 0.4);
    if (d > BALLOON_R + 0.5) {
        cairo_move_to(cr, cx + dx / d * BALLOON_R, cy + dy / d * BALLOON_R);
        cairo_line_to(cr, ax, ay);
        stroke_rec(cr, pl);
        cairo_arc(cr, ax, ay, 0.9, 0, 2 * M_PI);
        cairo_fill(cr);
    }
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, BALLOON_R, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    snprintf(buf, sizeof buf, "%d", n);
    set_font(l, SMALL_PT, 1);
    pango_layout_set_width(l, -1);
    show(cr, l, buf, cx, cy, 0.5, 0.5);
}

int layout_parts(const struct layout_input *in, struct layout_part *parts, int max)
{
    int n = 0;
    double r = in->bend_radius;
    char rbuf[32];

#define PART(num, nm, ...)                                                                         \
    do {                                                                                           \
        if (n < max) {                                                                             \
            parts[n].number = (num);                                                               \
            snprintf(parts[n].name, sizeof parts[n].name, "%s", nm);                               \
            snprintf(parts[n].size, sizeof parts[n].size, __VA_ARGS__);                            \
            n++;                                                                                   \
        }                                                                                          \
    } while (0)

    if (isfinite(r))
        snprintf(rbuf, sizeof rbuf, "R min %.2f m", r);
    else
        snprintf(rbuf, sizeof rbuf, "straight");
    PART(P_BENT, "Bent pipe", "%.2f m, OD %.1f / ID %.1f mm, %s, %.1f to %.1f deg",
         in->md[in->n - 1] - in->md[0], in->casing_od * 1e3, in->casing_id * 1e3, rbuf,
         in->inc[0] * 180 / M_PI, in->inc[in->n - 1] * 180 / M_PI);
    PART(P_TRANSITION, "Transition pipe", "to horizontal, %.0f deg turn",
         fmax(0, 90 - in->inc[in->n - 1] * 180 / M_PI));
    PART(P_HORIZONTAL, "Horizontal pipe", "%.1f m, same OD/ID as part 1", LAYOUT_HPIPE_LEN);
    PART(P_CHAIN, "Mass-spring chain", "%d blocks %s x %.3f m, %.2f kg each; %d springs %.0f N/m",
         in->nblock, in->chain_pipe ? in->chain_pipe : "", in->block_length, in->block_mass,
         in->nblock > 0 ? in->nblock - 1 : 0, in->spring_stiffness);
    PART(P_PULLEY, "Fixed pulleys on scaffolds", "2, for parts 18 and 19");
    PART(P_GAUGE, "Velocity gauges", "2: at the winch and at the mass block");
    PART(P_LOADCELL, "Load cells", "2: upper >= %.0f N, lower >= %.0f N", in->lab_force_upper,
         in->lab_force_lower);
    PART(P_SURFACE_PULLEY, "Surface pulley", "1, turns the upper wireline to the winch");
    PART(P_WIRELINE, "Wirelines", "upper %.2f m, lower %.2f m", in->wire_upper, in->wire_lower);
    if (in->circulation)
        PART(P_FLUID, "Fluid piping", "circulation loop (future tests)");
    PART(P_MASS, "Mass block (counterweight)", "%.1f kg", in->counterweight);
    if (in->circulation) {
        PART(P_FLOWMETER, "Flowmeter", "circulation rate");
        PART(P_SEPARATOR, "Two-phase separator", "cuttings from mud");
        PART(P_MUDTANK, "Mud tank", "after the separator");
        PART(P_CUTTINGS, "Cuttings tank", "after the separator");
        PART(P_PUMP, "Mud pump", "liquid flow");
    }
    PART(P_WINCH, "Winch & motor", "speed-controlled, trip %.3f m", in->trip);
    PART(P_SCAFFOLD_PIPE, "Scaffold for the bent pipe", "carries parts 1 and 5");
    PART(P_SCAFFOLD_MASS, "Scaffold for the mass block", "carries the pulley of part 11");
    if (in->circulation)
        PART(P_TEE, "Pipe T & seal", "both ends of part 1");
#undef PART
    return n;
}

double layout_scale(const struct layout_input *in, double w, double h)
{
    struct geom g;
    double X[4096], Z[4096];
    struct layout_input tmp = *in;
    size_t k;

    if (tmp.n > 4096)
        tmp.n = 4096;
    geom_build(&g, &tmp, X, Z);
    for (k = 0; k < sizeof scales / sizeof scales[0]; k++) {
        double s = PT_PER_M / scales[k];
        if ((g.xmax - g.xmin) * s <= w && (g.zmax - g.zmin) * s <= h)
            return scales[k];
    }
    return scales[sizeof scales / sizeof scales[0] - 1];
}

/* Draw the parts list and the title block in the right column; returns 0. */
static void draw_column(cairo_t *cr, PangoLayout *l, const struct layout_input *in, double x,
                        double y, double w, double h, double scale_n)
{
    struct layout_part parts[LAYOUT_MAX_PARTS];
    int np = layout_parts(in, parts, LAYOUT_MAX_PARTS), i;
    double yy = y, th, tb_h = 92, numw = 16, namew = 84;
    char buf[512], *e1, *e2;

    set_font(l, TEXT_PT + 1, 1);
    pango_layout_set_width(l, -1);
    yy += show(cr, l, "Parts list", x, yy, 0, 0) + 3;
    cairo_set_line_width(cr, 0.5);
    cairo_move_to(cr, x, yy);
    cairo_line_to(cr, x + w, yy);
    cairo_stroke(cr);
    yy += 2;
    for (i = 0; i < np; i++) {
        double h1, h2, hh;
        snprintf(buf, sizeof buf, "%d", parts[i].number);
        set_font(l, SMALL_PT, 1);
        pango_layout_set_width(l, -1);
        show(cr, l, buf, x + numw - 4, yy, 1, 0);
        e1 = g_markup_escape_text(parts[i].name, -1);
        e2 = g_markup_escape_text(parts[i].size, -1);
        set_font(l, SMALL_PT, 0);
        pango_layout_set_width(l, (int)(namew * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
        h1 = show(cr, l, e1, x + numw, yy, 0, 0);
        pango_layout_set_width(l, (int)((w - numw - namew - 4) * PANGO_SCALE));
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        h2 = show(cr, l, e2, x + numw + namew + 4, yy, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        g_free(e1);
        g_free(e2);
        hh = fmax(h1, h2);
        yy += hh + 1.5;
    }
    pango_layout_set_width(l, -1);

    /* Legend of line styles. */
    yy += 6;
    set_font(l, SMALL_PT, 0);
    {
        static const double dash[] = {2.0, 1.5};
        cairo_set_source_rgb(cr, 0.70, 0.12, 0.10);
        cairo_rectangle(cr, x, yy + 2, 14, 3);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        yy += show(cr, l, "chain at the start of the trip", x + 20, yy, 0, 0) + 2;
        cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
        cairo_set_line_width(cr, 0.45);
        cairo_set_dash(cr, dash, 2, 0);
        cairo_rectangle(cr, x, yy + 2, 14, 3);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        snprintf(buf, sizeof buf, "chain after the trip (%.3f m)", in->trip);
        yy += show(cr, l, buf, x + 20, yy, 0, 0) + 2;
    }

    /* Title block at the bottom of the column. */
    {
        double ty = y + h - tb_h;
        char date[64];
        cairo_set_line_width(cr, 0.8);
        cairo_rectangle(cr, x, ty, w, tb_h);
        cairo_stroke(cr);
        cairo_move_to(cr, x, ty + 30);
        cairo_line_to(cr, x + w, ty + 30);
        cairo_set_line_width(cr, 0.4);
        cairo_stroke(cr);
        set_font(l, TITLE_PT, 1);
        pango_layout_set_width(l, (int)((w - 8) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
        e1 = g_markup_escape_text(in->name ? in->name : "", -1);
        th = show(cr, l, e1, x + 4, ty + 3, 0, 0);
        g_free(e1);
        (void)th;
        set_font(l, SMALL_PT, 0);
        show(cr, l, "Lab bent-pipe hookload rig: side elevation", x + 4, ty + 17, 0, 0);
        snprintf(date, sizeof date, "%s", in->date ? in->date : "");
        snprintf(buf, sizeof buf,
                 "Scale 1:%.0f on A4 (all lengths to scale)\nLength factor field/lab %.1f\n"
                 "Date %s\nDrawn by bendrig",
                 scale_n, in->factor, date);
        set_font(l, TEXT_PT, 0);
        show(cr, l, buf, x + 4, ty + 34, 0, 0);
        if (in->source) {
            e1 = g_markup_escape_text(in->source, -1);
            set_font(l, SMALL_PT - 0.5, 0);
            show(cr, l, e1, x + 4, ty + tb_h - 3, 0, 1);
            g_free(e1);
        }
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_NONE);
        pango_layout_set_width(l, -1);
    }
}

int layout_draw(struct _cairo *cr_, const struct layout_input *in, double x, double y, double w,
                double h)
{
    cairo_t *cr = (cairo_t *)cr_;
    PangoLayout *l;
    struct geom g;
    struct view v;
    struct plot_placer pl;
    struct plot_rect bounds;
    double X[4096], Z[4096], dw, dh, scale_n, px, pz, inc, ytop;
    double odw, idw, s_chain_top = 0, s_chain_bot = 0;
    struct layout_input tmp = *in;
    char buf[128];
    int i;

    if (tmp.n > 4096)
        tmp.n = 4096;
    if (tmp.n < 2)
        return -1;
    in = &tmp;
    l = pango_cairo_create_layout(cr);
    cairo_save(cr);
    geom_build(&g, in, X, Z);

    /* Heading, then the drawing box left of the parts column. */
    set_font(l, TITLE_PT + 1, 1);
    ytop = y + show(cr, l, "Rig layout, side elevation", x, y, 0, 0) + 4;
    dw = w - SHEET_COLUMN - SHEET_GAP;
    dh = y + h - ytop;
    scale_n = layout_scale(in, dw, dh);
    v.s = PT_PER_M / scale_n;
    v.xmin = g.xmin, v.zmin = g.zmin;
    v.ox = x + (dw - (g.xmax - g.xmin) * v.s) / 2;
    v.oy = ytop + (dh - (g.zmax - g.zmin) * v.s) / 2;
    bounds.x0 = x, bounds.y0 = ytop, bounds.x1 = x + dw, bounds.y1 = y + h;
    plot_placer_init(&pl, bounds);

    /* Scaffolds (parts 18, 19) and the floor, behind everything. */
    scaffold(cr, &v, g.up_x - 0.6, fmax(g.xe, g.xt) + 0.3, g.up_z - LAYOUT_PULLEY_R - 0.05,
             g.zfloor, &pl);
    scaffold(cr, &v, g.cw_x - 0.45, g.cw_x + 0.45, g.cw_z - LAYOUT_PULLEY_R - 0.05, g.zfloor, &pl);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, PX(&v, g.xmin + 0.2), PY(&v, g.zfloor));
    cairo_line_to(cr, PX(&v, g.xmax - 0.2), PY(&v, g.zfloor));
    stroke_rec(cr, &pl);
    for (px = g.xmin + 0.3; px < g.xmax - 0.2; px += 0.3) {
        cairo_move_to(cr, PX(&v, px), PY(&v, g.zfloor));
        cairo_line_to(cr, PX(&v, px - 0.15), PY(&v, g.zfloor + 0.15));
    }
    cairo_set_line_width(cr, 0.3);
    cairo_stroke(cr);

    /* Pipes 1-3: steel wall (OD) with the bore (ID), to scale. */
    odw = fmax(in->casing_od * v.s, 2.0);
    idw = fmax(in->casing_id * v.s, odw - 0.8);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_source_rgb(cr, 0.35, 0.38, 0.42);
    cairo_set_line_width(cr, odw);
    trace(cr, &v, &g, 0, g.L + g.lt + LAYOUT_HPIPE_LEN);
    stroke_rec(cr, &pl);
    cairo_set_source_rgb(cr, 0.93, 0.95, 0.97);
    cairo_set_line_width(cr, idw);
    trace(cr, &v, &g, 0, g.L + g.lt + LAYOUT_HPIPE_LEN);
    cairo_stroke(cr);
    /* Joints between the parts: short ticks across the wall. */
    {
        double sj[2] = {g.L, g.L + g.lt};
        for (i = 0; i < 2; i++) {
            double nx, nz;
            path_at(&g, sj[i], &px, &pz, &inc);
            nx = cos(inc), nz = -sin(inc); /* normal to the axis */
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 0.6);
            cairo_move_to(cr, PX(&v, px) + nx * (odw / 2 + 2), PY(&v, pz) + nz * (odw / 2 + 2));
            cairo_line_to(cr, PX(&v, px) - nx * (odw / 2 + 2), PY(&v, pz) - nz * (odw / 2 + 2));
            cairo_stroke(cr);
        }
    }

    /* Wirelines (part 9): the upper one from the chain top out of the pipe,
       over the scaffold pulley and the surface pulley to the winch; the lower
       one from the chain bottom through parts 2 and 3 over its pulley to the
       mass block. */
    for (i = 0; i < in->nblock; i++) {
        double t = fmin(in->block[i].top, in->block[i].bottom);
        double b = fmax(in->block[i].top, in->block[i].bottom);
        if (i == 0 || t < s_chain_top)
            s_chain_top = t;
        if (i == 0 || b > s_chain_bot)
            s_chain_bot = b;
    }
    cairo_set_source_rgb(cr, 0.05, 0.25, 0.6);
    cairo_set_line_width(cr, 0.7);
    trace(cr, &v, &g, 0, s_chain_top);
    {
        double tx, tz;
        path_at(&g, 0, &tx, &tz, &inc);
        cairo_move_to(cr, PX(&v, 0), PY(&v, 0));
        cairo_line_to(cr, PX(&v, 0), PY(&v, g.up_z));
        cairo_arc_negative(cr, PX(&v, g.up_x), PY(&v, g.up_z), LAYOUT_PULLEY_R * v.s, 0, M_PI);
        cairo_line_to(cr, PX(&v, g.fl_x + LAYOUT_PULLEY_R), PY(&v, g.fl_z));
        cairo_arc(cr, PX(&v, g.fl_x), PY(&v, g.fl_z), LAYOUT_PULLEY_R * v.s, 0, M_PI / 2);
        cairo_line_to(cr, PX(&v, g.winch_x), PY(&v, g.fl_z + LAYOUT_PULLEY_R));
    }
    stroke_rec(cr, &pl);
    trace(cr, &v, &g, s_chain_bot, g.L + g.lt + LAYOUT_HPIPE_LEN);
    cairo_line_to(cr, PX(&v, g.cw_x), PY(&v, g.zt));
    cairo_arc(cr, PX(&v, g.cw_x), PY(&v, g.cw_z), LAYOUT_PULLEY_R * v.s, -M_PI / 2, 0);
    cairo_line_to(cr, PX(&v, g.cw_x + LAYOUT_PULLEY_R), PY(&v, g.cw_top));
    stroke_rec(cr, &pl);

    /* Pulleys (parts 5 and 8). */
    {
        double cxs[3] = {g.up_x, g.fl_x, g.cw_x}, czs[3] = {g.up_z, g.fl_z, g.cw_z};
        for (i = 0; i < 3; i++) {
            double r = LAYOUT_PULLEY_R * v.s;
            cairo_new_sub_path(cr);
            cairo_arc(cr, PX(&v, cxs[i]), PY(&v, czs[i]), r, 0, 2 * M_PI);
            cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
            cairo_set_line_width(cr, 0.8);
            cairo_stroke(cr);
            cairo_arc(cr, PX(&v, cxs[i]), PY(&v, czs[i]), 1.0, 0, 2 * M_PI);
            cairo_fill(cr);
            rec_box(&pl, PX(&v, cxs[i]) - r, PY(&v, czs[i]) - r, PX(&v, cxs[i]) + r,
                    PY(&v, czs[i]) + r);
        }
    }

    /* Winch & motor (17) on the floor; load cell (7) and velocity gauge (6) beside it. */
    {
        double wx = PX(&v, g.winch_x), wy = PY(&v, g.fl_z + LAYOUT_PULLEY_R), r = 0.25 * v.s;
        double lcx = PX(&v, g.winch_x + 1.5), gx = PX(&v, g.winch_x + 0.8);
        cairo_rectangle(cr, wx - r * 1.6, PY(&v, g.zfloor) - r * 2.4, r * 3.2, r * 2.4);
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_set_line_width(cr, 0.6);
        cairo_stroke(cr);
        cairo_new_sub_path(cr);
        cairo_arc(cr, wx, wy, r, 0, 2 * M_PI);
        cairo_stroke(cr);
        rec_box(&pl, wx - r * 1.6, PY(&v, g.zfloor) - r * 2.4, wx + r * 1.6, PY(&v, g.zfloor));
        instrument(cr, lcx, wy, 0.22 * v.s, 0.12 * v.s, 0.95, 0.8, 0.2, &pl);
        instrument(cr, gx, wy, 0.14 * v.s, 0.14 * v.s, 0.4, 0.75, 0.45, &pl);
        /* Mass block (11) with its load cell (7) and velocity gauge (6). */
        cairo_rectangle(cr, PX(&v, g.cw_x + LAYOUT_PULLEY_R - g.cw_side / 2), PY(&v, g.cw_top),
                        g.cw_side * v.s, g.cw_side * v.s);
        cairo_set_source_rgb(cr, 0.25, 0.25, 0.28);
        cairo_fill(cr);
        rec_box(&pl, PX(&v, g.cw_x + LAYOUT_PULLEY_R - g.cw_side / 2), PY(&v, g.cw_top),
                PX(&v, g.cw_x + LAYOUT_PULLEY_R + g.cw_side / 2), PY(&v, g.cw_top + g.cw_side));
        instrument(cr, PX(&v, g.cw_x + LAYOUT_PULLEY_R), PY(&v, (g.cw_z + g.cw_top) / 2 + 0.1),
                   0.12 * v.s, 0.22 * v.s, 0.95, 0.8, 0.2, &pl);
        instrument(cr, PX(&v, g.cw_x + LAYOUT_PULLEY_R), PY(&v, g.cw_top - 0.25), 0.14 * v.s,
                   0.14 * v.s, 0.4, 0.75, 0.45, &pl);
    }

    /* Circulation parts (10, 12-16, 20), for future tests, when asked for. */
    if (in->circulation) {
        double bx = fmax(0.3, g.xe * 0.1), bw = 0.55, gap = 0.15, bz1 = g.zfloor;
        const char *names[5] = {"12", "13", "14", "15", "16"};
        double bxs[5];
        for (i = 0; i < 5; i++) {
            bxs[i] = bx + i * (bw + gap);
            equipment(cr, l, &v, bxs[i], bz1 - (i == 1 ? 0.7 : 0.5), bxs[i] + bw, bz1, names[i],
                      &pl);
        }
        cairo_set_source_rgb(cr, 0.1, 0.45, 0.75);
        cairo_set_line_width(cr, 0.9);
        /* Fluid piping from the pipe T at the horizontal end down to the row of boxes,
           through them, and back up to the T at the top. */
        cairo_move_to(cr, PX(&v, g.xh - 0.1), PY(&v, g.zt));
        cairo_line_to(cr, PX(&v, g.xh - 0.1), PY(&v, bz1 - 0.85));
        cairo_line_to(cr, PX(&v, bxs[4] + bw / 2), PY(&v, bz1 - 0.85));
        cairo_line_to(cr, PX(&v, bxs[4] + bw / 2), PY(&v, bz1 - 0.5));
        cairo_move_to(cr, PX(&v, bxs[0]), PY(&v, bz1 - 0.25));
        cairo_line_to(cr, PX(&v, g.up_x - 0.52), PY(&v, bz1 - 0.25));
        cairo_line_to(cr, PX(&v, g.up_x - 0.52), PY(&v, 0.15));
        cairo_line_to(cr, PX(&v, -0.05), PY(&v, 0.15));
        stroke_rec(cr, &pl);
        /* Pipe T & seal at both ends. */
        instrument(cr, PX(&v, 0), PY(&v, 0.15), 0.16 * v.s, 0.12 * v.s, 0.55, 0.55, 0.6, &pl);
        instrument(cr, PX(&v, g.xh - 0.1), PY(&v, g.zt), 0.12 * v.s, 0.16 * v.s, 0.55, 0.55, 0.6,
                   &pl);
    }

    /* The chain (4): after the trip dashed, at the start solid. */
    draw_chain(cr, &v, &g, in, in->trip, 1, &pl);
    draw_chain(cr, &v, &g, in, 0, 0, &pl);

    /* Dimension lines: overall length and height. */
    {
        double x0 = PX(&v, g.winch_x - 0.4), x1 = PX(&v, g.cw_x + LAYOUT_PULLEY_R + 0.45);
        double yd = PY(&v, g.zfloor + 0.55), z0 = g.up_z - LAYOUT_PULLEY_R;
        double xv = PX(&v, g.xmin + 0.15);
        cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
        cairo_set_line_width(cr, 0.3);
        cairo_move_to(cr, x0, PY(&v, g.zfloor) + 2), cairo_line_to(cr, x0, yd + 3);
        cairo_move_to(cr, x1, PY(&v, g.zfloor) + 2), cairo_line_to(cr, x1, yd + 3);
        cairo_move_to(cr, xv - 3, PY(&v, z0)), cairo_line_to(cr, PX(&v, g.up_x) - 6, PY(&v, z0));
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "overall length %.2f m", (x1 - x0) / v.s);
        dimension(cr, l, x0, yd, x1, yd, buf, 0, &pl);
        snprintf(buf, sizeof buf, "height %.2f m", g.zfloor - z0);
        dimension(cr, l, xv, PY(&v, z0), xv, PY(&v, g.zfloor), buf, 1, &pl);
    }

    /* Scale bar: 0 .. 1 .. 2 m, bottom left of the drawing. */
    {
        double sx = x + 4, sy = y + h - 8, len = v.s;
        int k, nseg = len < 25 ? 5 : 2;
        set_font(l, SMALL_PT, 0);
        pango_layout_set_width(l, -1);
        for (k = 0; k < nseg; k++) {
            cairo_rectangle(cr, sx + k * len, sy, len, 3);
            cairo_set_source_rgb(cr, k % 2 ? 1 : 0, k % 2 ? 1 : 0, k % 2 ? 1 : 0);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 0.4);
            cairo_stroke(cr);
        }
        for (k = 0; k <= nseg; k++) {
            snprintf(buf, sizeof buf, k == nseg ? "%d m" : "%d", k);
            show(cr, l, buf, sx + k * len, sy - 1, k == nseg ? 0.2 : 0.5, 1);
        }
        rec_box(&pl, sx - 4, sy - 10, sx + nseg * len + 12, sy + 4);
    }

    /* Call-outs, most constrained first. */
    {
        double ax, az;
        const struct layout_block *mid = &in->block[in->nblock / 2];
        /* Part 1 is pointed at where the chain is not. */
        path_at(&g, s_chain_top > 0.3 * g.L ? 0.5 * s_chain_top : 0.5 * (s_chain_bot + g.L), &ax,
                &az, &inc);
        balloon(cr, l, &pl, P_BENT, PX(&v, ax) + odw / 2 * cos(inc),
                PY(&v, az) - odw / 2 * sin(inc));
        path_at(&g, g.L + g.lt / 2, &ax, &az, &inc);
        balloon(cr, l, &pl, P_TRANSITION, PX(&v, ax), PY(&v, az) + odw / 2);
        path_at(&g, g.L + g.lt + LAYOUT_HPIPE_LEN * 0.6, &ax, &az, &inc);
        balloon(cr, l, &pl, P_HORIZONTAL, PX(&v, ax), PY(&v, az) + odw / 2);
        if (in->nblock > 0) {
            path_at(&g, (mid->top + mid->bottom) / 2, &ax, &az, &inc);
            balloon(cr, l, &pl, P_CHAIN, PX(&v, ax), PY(&v, az));
        }
        balloon(cr, l, &pl, P_PULLEY, PX(&v, g.up_x), PY(&v, g.up_z - LAYOUT_PULLEY_R));
        balloon(cr, l, &pl, P_PULLEY, PX(&v, g.cw_x), PY(&v, g.cw_z - LAYOUT_PULLEY_R));
        balloon(cr, l, &pl, P_SURFACE_PULLEY, PX(&v, g.fl_x), PY(&v, g.fl_z - LAYOUT_PULLEY_R));
        balloon(cr, l, &pl, P_GAUGE, PX(&v, g.winch_x + 0.8),
                PY(&v, g.fl_z + LAYOUT_PULLEY_R) - 0.07 * v.s);
        balloon(cr, l, &pl, P_LOADCELL, PX(&v, g.winch_x + 1.5),
                PY(&v, g.fl_z + LAYOUT_PULLEY_R) - 0.06 * v.s);
        balloon(cr, l, &pl, P_GAUGE, PX(&v, g.cw_x + LAYOUT_PULLEY_R) + 0.07 * v.s,
                PY(&v, g.cw_top - 0.25));
        balloon(cr, l, &pl, P_LOADCELL, PX(&v, g.cw_x + LAYOUT_PULLEY_R) + 0.06 * v.s,
                PY(&v, (g.cw_z + g.cw_top) / 2 + 0.1));
        balloon(cr, l, &pl, P_MASS, PX(&v, g.cw_x + LAYOUT_PULLEY_R + g.cw_side / 2),
                PY(&v, g.cw_top + g.cw_side / 2));
        balloon(cr, l, &pl, P_WINCH, PX(&v, g.winch_x), PY(&v, g.zfloor) - 0.6 * v.s);
        balloon(cr, l, &pl, P_WIRELINE, PX(&v, (g.fl_x + g.up_x) / 2 - LAYOUT_PULLEY_R),
                PY(&v, (g.up_z + g.fl_z) / 2));
        balloon(cr, l, &pl, P_WIRELINE, PX(&v, (g.xh + g.cw_x) / 2), PY(&v, g.zt));
        balloon(cr, l, &pl, P_SCAFFOLD_PIPE, PX(&v, fmax(g.xe, g.xt) + 0.3),
                PY(&v, g.zfloor - 0.5));
        balloon(cr, l, &pl, P_SCAFFOLD_MASS, PX(&v, g.cw_x - 0.45), PY(&v, g.zfloor - 0.3));
        if (in->circulation) {
            balloon(cr, l, &pl, P_FLUID, PX(&v, g.up_x - 0.52), PY(&v, g.zfloor * 0.6));
            balloon(cr, l, &pl, P_TEE, PX(&v, 0.1), PY(&v, 0.15));
            balloon(cr, l, &pl, P_TEE, PX(&v, g.xh - 0.1), PY(&v, g.zt) + 0.1 * v.s);
        }
    }
    plot_placer_free(&pl);

    /* The parts column. */
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_column(cr, l, in, x + w - SHEET_COLUMN, y, SHEET_COLUMN, h, scale_n);
    g_object_unref(l);
    cairo_restore(cr);
    return cairo_status(cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
}

int layout_write(const char *path, const struct layout_input *in, struct diag *d)
{
    struct page_doc doc;
    char title[256];
    struct page_meta m = {0};

    snprintf(title, sizeof title, "Rig layout: %s", in->name ? in->name : "");
    m.title = title;
    m.subject = "Lab bent-pipe hookload rig, side elevation to scale";
    m.creator = "bendrig " PACKAGE_VERSION;
    m.date = page_date();
    if (page_open(&doc, path, LAYOUT_PAGE_W, LAYOUT_PAGE_H, &m, d) < 0)
        return -1;
    doc.numbers = 0;
    if (layout_draw((struct _cairo *)doc.cr, in, SHEET_MARGIN, SHEET_MARGIN,
                    LAYOUT_PAGE_W - 2 * SHEET_MARGIN, LAYOUT_PAGE_H - 2 * SHEET_MARGIN) < 0) {
        cairo_status_t st = cairo_status(doc.cr);
        page_abort(&doc);
        return diag_set(d, EXIT_SYSTEM, path, 0, 0, "cannot draw the layout: %s",
                        cairo_status_to_string(st));
    }
    return page_close(&doc, d);
}
