/* Unit tests for the plot module: nice numbers and ticks, the label placer, drawing. */
#include <cairo.h>
#include <stdlib.h>

#include "plot-cairo.h"
#include "testlib.h"

/* Count non-white pixels of an RGB24 image surface. */
static long inked(cairo_surface_t *s)
{
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s), x, y;
    unsigned char *data;
    long n = 0;

    cairo_surface_flush(s);
    data = cairo_image_surface_get_data(s);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned int px = *(unsigned int *)(data + y * stride + 4 * x) & 0xffffff;
            n += px != 0xffffff;
        }
    return n;
}

int main(void)
{
    struct plot_ticks t;
    double lo, hi;
    struct plot_placer pl;
    struct plot_rect bounds = {0, 0, 100, 100}, a, b;
    struct plot p;
    double x[50], y[50];
    int i, hits;

    /* Heckbert 1990: nice(v) rounds to 1, 2, 5 x 10^k (round: f<1.5->1, <3->2, <7->5). */
    test_abs(plot_nice(668, 0), 1000, 1e-9, "nice ceiling of 668 is 1000");
    test_abs(plot_nice(668, 1), 500, 1e-9, "nice rounding of 668 is 500 (6.68 < 7)");
    test_abs(plot_nice(0.25, 1), 0.2, 1e-12, "nice rounding of 0.25 is 0.2 (2.5 < 3)");
    test_abs(plot_nice(1.4, 1), 1, 1e-12, "nice rounding of 1.4 is 1");
    test_abs(plot_nice(0, 1), 1, 0, "nice of 0 falls back to 1");
    test_rel(plot_nice(3.2e-7, 1), 5e-7, 1e-12, "nice rounding of 3.2e-7 is 5e-7 (3.2 >= 3)");

    /* 0..668 m (the C-47 bend), 6 ticks: span 1000, step nice(1000/5 = 200) = 200,
       widened to 0..800, ticks 0 200 400 600 800. */
    lo = 0, hi = 668;
    plot_ticks(&lo, &hi, 6, 1, &t);
    test_abs(t.step, 200, 1e-9, "ticks 0..668: step 200");
    test_abs(t.first, 0, 1e-9, "ticks 0..668: first 0");
    test_ok(t.n == 5, "ticks 0..668: 5 ticks");
    test_abs(hi, 800, 1e-9, "ticks 0..668: range widened to 800");
    test_ok(t.decimals == 0, "ticks 0..668: no decimals");

    /* 0.3..0.97, 5 ticks: span nice(0.67) = 1, step nice(0.25) = 0.2, 0.2..1.0. */
    lo = 0.3, hi = 0.97;
    plot_ticks(&lo, &hi, 5, 1, &t);
    test_abs(t.step, 0.2, 1e-12, "ticks 0.3..0.97: step 0.2");
    test_abs(t.first, 0.2, 1e-12, "ticks 0.3..0.97: first 0.2");
    test_ok(t.n == 5, "ticks 0.3..0.97: 5 ticks (0.2 .. 1.0)");
    test_ok(t.decimals == 1, "ticks 0.3..0.97: one decimal");

    /* Without widening, only ticks inside the range: 0.4, 0.6, 0.8. */
    lo = 0.3, hi = 0.97;
    plot_ticks(&lo, &hi, 5, 0, &t);
    test_abs(t.first, 0.4, 1e-12, "unwidened ticks 0.3..0.97 start at 0.4");
    test_ok(t.n == 3, "unwidened ticks 0.3..0.97: 3 ticks");
    test_abs(lo, 0.3, 0, "unwidened range keeps its low end");

    /* A reversed and negative range: -1981..0 N; span nice(1981) = 2000 (1.981 <= 2),
       step nice(2000/4 = 500) = 500, widened to -2000..0: 5 ticks. */
    lo = 0, hi = -1981;
    plot_ticks(&lo, &hi, 5, 1, &t);
    test_abs(t.step, 500, 1e-9, "ticks -1981..0: step 500");
    test_abs(lo, -2000, 1e-9, "ticks -1981..0: widened to -2000");
    test_ok(t.n == 5, "ticks -1981..0: -2000 -1500 -1000 -500 0");

    /* A flat range 5..5 is padded by 10 %: 4.5..5.5, step nice(1/4) = 0.2, 4.4..5.6. */
    lo = 5, hi = 5;
    plot_ticks(&lo, &hi, 5, 1, &t);
    test_ok(hi > lo, "flat range gets a width");
    test_abs(t.step, 0.2, 1e-12, "flat range 5: step 0.2");
    test_ok(t.n == 7, "flat range 5: 7 ticks 4.4..5.6");

    /* Autorange keeps every value off the frame (issue 14: a DLS of 5.97 deg/30 m was
       clipped on a 0..6 axis): 0..5.97 gets 4 % of 5.97 = 0.2388 on each side, and the
       vertical reference lines widen x. */
    {
        struct plot_ticks xt, yt;
        double dx[2] = {100, 300}, dy[2] = {0, 5.97};
        plot_init(&p, "DLS", "MD", "m", "DLS", "deg/30 m");
        plot_add(&p, "dls", dx, dy, 2, PLOT_LINE, PLOT_SOLID);
        plot_add_xref(&p, 50, "section top");
        plot_autorange(&p, 5, 5, &xt, &yt);
        test_abs(p.y.max, 5.97 + 0.2388, 1e-9, "5.97 sits 4 % of the span below the top");
        test_abs(p.y.min, -0.2388, 1e-9, "0 sits 4 % of the span above the bottom");
        test_ok(yt.first + (yt.n - 1) * yt.step <= p.y.max + 1e-9 && yt.first >= p.y.min,
                "ticks lie inside the range");
        test_abs(p.x.min, 50 - 0.04 * 250, 1e-9, "a vertical reference line widens the x range");
    }

    /* Segment-rectangle tests (closed-form cases). */
    a.x0 = 10, a.y0 = 10, a.x1 = 20, a.y1 = 20;
    test_ok(plot_seg_hits_rect(0, 15, 30, 15, a), "a segment through a box hits it");
    test_ok(!plot_seg_hits_rect(0, 0, 30, 5, a), "a segment above a box misses it");
    test_ok(plot_seg_hits_rect(15, 15, 50, 50, a), "a segment starting inside hits");
    test_ok(!plot_seg_hits_rect(0, 12, 12, 0, a), "a diagonal cutting past a corner misses");
    test_ok(plot_seg_hits_rect(5, 18, 18, 5, a), "a diagonal cutting the corner hits");

    /* The placer never stacks two labels on one anchor. */
    plot_placer_init(&pl, bounds);
    hits = plot_placer_place(&pl, 50, 50, 20, 8, &a);
    test_ok(hits == 0, "first label placed without overlap");
    hits = plot_placer_place(&pl, 50, 50, 20, 8, &b);
    test_ok(hits == 0, "second label at the same anchor placed without overlap");
    test_ok(!(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1),
            "the two label boxes do not overlap");
    /* A line along y = 50 to the right keeps labels off it. */
    plot_placer_free(&pl);
    plot_placer_init(&pl, bounds);
    plot_placer_seg(&pl, 50, 50, 100, 50);
    hits = plot_placer_place(&pl, 50, 50, 20, 8, &a);
    test_ok(hits == 0 && plot_placer_hits(&pl, a) == 1, "label kept off a drawn segment");
    /* Bounds count as a hit: a label at the corner moves inward. */
    hits = plot_placer_place(&pl, 99, 99, 20, 8, &a);
    test_ok(hits == 0 && a.x1 <= 100 && a.y1 <= 100, "label at the corner stays inside");
    plot_placer_free(&pl);

    /* Drawing: a sine on an image surface inks pixels and returns 0. */
    {
        cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 300, 200);
        cairo_t *cr = cairo_create(s);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        test_ok(inked(s) == 0, "blank surface has no ink");
        for (i = 0; i < 50; i++)
            x[i] = i * 0.1, y[i] = sin(x[i]);
        plot_init(&p, "Sine", "x", "m", "y", "N");
        test_str(p.y.unit, "N", "plot_init stores the unit");
        plot_add(&p, "sin x", x, y, 50, PLOT_LINE, PLOT_SOLID);
        plot_add_note(&p, x[20], y[20], "x = 2 m");
        plot_add_ref(&p, 0, "y = 0");
        test_ok(plot_draw(cr, &p, 0, 0, 300, 200) == 0, "plot_draw succeeds");
        test_ok(inked(s) > 1000, "plot_draw inks the surface");
        test_ok(p.x.min <= 0 && p.x.max >= 4.9, "x range covers the data");
        test_ok(p.y.min <= -1 && p.y.max >= 1, "y range covers the data");
        /* To scale: 10 m wide, 1 m tall data in a 300 x 200 box keeps 1 m = 1 m. */
        plot_init(&p, NULL, "x", "m", "y", "m");
        p.equal_aspect = 1;
        plot_add(&p, "", x, y, 50, PLOT_LINE, PLOT_SOLID);
        test_ok(plot_draw(cr, &p, 0, 0, 300, 200) == 0, "equal-aspect plot draws");
        test_ok(p.y.max - p.y.min > 2.5, "equal aspect widens the short axis");
        cairo_destroy(cr);
        cairo_surface_destroy(s);
    }
    test_ok(plot_add_note(&p, 0, 0, "a") == 0, "note added");
    for (i = 0; i < PLOT_MAX_SERIES; i++)
        plot_add(&p, "s", x, y, 1, PLOT_LINE, PLOT_SOLID);
    test_ok(plot_add(&p, "s", x, y, 1, PLOT_LINE, PLOT_SOLID) == -1,
            "a full plot refuses a series");
    return test_done();
}
