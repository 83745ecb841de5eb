/* The rig of one pair as built: parts, lengths, masses and buy specifications (see assembly.h). */
#include "assembly.h"

#include <math.h>
#include <string.h>

#include "angle.h"

/* Least radial gap a coil keeps from the casing's drift on each side [m]. */
#define ASSEMBLY_COIL_GAP 0.003
/* Billed rope lengths are whole centimetres. */
#define ASSEMBLY_ROPE_STEP 0.01

/* The Wahl factor of spring index C (Wahl 1963, eq. 2.8). */
static double wahl(double C)
{
    return (4 * C - 1) / (4 * C - 4) + 0.615 / C;
}

/*
 * Size an extension spring of rate k for largest load F (free length free, 0 = close-wound
 * from its coils) with a coil OD of at most od_max: the wire from the stress at the rated
 * load at index ASSEMBLY_SPRING_INDEX, or at the largest coil when that is too wide.
 */
static void spring_size(double k, double F, double free, double od_max, double room,
                        struct assembly_spring *s)
{
    double tau = ASSEMBLY_SPRING_TAU * ASSEMBLY_SPRING_UTS, C = ASSEMBLY_SPRING_INDEX, d, D, n;
    int i;

    memset(s, 0, sizeof *s);
    if (!(k > 0) || !isfinite(k) || !(F > 0))
        return;
    s->fitted = 1;
    s->rate = k;
    s->load = F;
    s->rated_load = F * ASSEMBLY_SPRING_MARGIN;
    s->od_max = od_max;
    s->room = room;
    /* tau = K_w 8 F D / (pi d^3) with D = C d: d = sqrt(K_w 8 F C / (pi tau)) */
    d = sqrt(wahl(C) * 8 * s->rated_load * C / (ANGLE_PI * tau));
    D = C * d;
    for (i = 0; i < 40 && D + d > od_max; i++) { /* a coil too wide for the drift */
        D = od_max - d;
        if (D <= 2 * d)
            break;
        C = D / d;
        d = cbrt(wahl(C) * 8 * s->rated_load * D / (ANGLE_PI * tau));
    }
    /* k = G d^4 / (8 D^3 n): whole coils, then the coil diameter that gives k with them
       (a smaller coil than the stress allows: the stress only falls) */
    n = ASSEMBLY_SPRING_G * pow(d, 4) / (8 * pow(D, 3) * k);
    s->coils = n < 1 ? 1 : (int)ceil(n);
    D = cbrt(ASSEMBLY_SPRING_G * pow(d, 4) / (8 * s->coils * k));
    s->wire_d = d;
    s->coil_od = D + d;
    /* close-wound body (coils + 1) d, and a hook of one coil diameter at each end */
    s->free_length = (s->coils + 1) * d + ASSEMBLY_SPRING_HOOKS * D;
    if (free > 0 && free > s->free_length)
        s->free_length = free; /* the gap between blocks it must span */
    s->loaded_length = s->free_length + F / k;
    s->max_length = s->free_length + s->rated_load / k;
    s->fits = s->coil_od <= od_max && D > 2 * d && s->loaded_length <= room &&
              (free <= 0 || (s->coils + 1) * d + ASSEMBLY_SPRING_HOOKS * D <= free);
}

/* The least tackle 1:t whose spring would fit the room of s (assembly.h), 0 = none. */
static int spring_tackle(const struct assembly_spring *s)
{
    struct assembly_spring t;
    int k;

    if (!s->fitted || s->fits)
        return 0;
    for (k = 2; k <= ASSEMBLY_MAX_TACKLE; k++) {
        spring_size(s->rate * k * k, s->load * k, 0, s->od_max, s->room, &t);
        if (t.fits)
            return k;
    }
    return 0;
}

/* Rope to buy for a drawn route: at least the route, at most the route plus the allowance. */
static double rope_to_buy(double drawn, double allowance)
{
    /* whole steps, divided (not multiplied) back, so 11.2 prints as 11.2 */
    double up = ceil(drawn / ASSEMBLY_ROPE_STEP) / (1 / ASSEMBLY_ROPE_STEP);
    double down = floor((drawn + allowance) / ASSEMBLY_ROPE_STEP) / (1 / ASSEMBLY_ROPE_STEP);

    return down > up ? down : up;
}

void assembly_layout_input(const struct scale_result *r, const struct assembly *a,
                           struct layout_input *li)
{
    const struct scale_candidate *cd = &r->cand[a->cand];
    const struct scale_chain *ch = &cd->chain[a->chain];
    int i;

    li->factor = r->factor;
    li->n = r->profile_n;
    li->md = r->profile_md;
    li->inc = r->profile_inc;
    li->bend_radius = r->lab_radius;
    li->casing_od = r->casing_od;
    li->casing_id = r->casing_id;
    li->casing_drift = r->casing_drift;
    li->chain_pipe = a->chain_pipe;
    li->chain_od = a->chain_od;
    li->block_od = a->block_od;
    li->nblock = ch->nblock < LAYOUT_MAX_BLOCKS ? ch->nblock : LAYOUT_MAX_BLOCKS;
    for (i = 0; i < li->nblock; i++) {
        li->block[i].top = ch->block[i].top;
        li->block[i].bottom = ch->block[i].bottom;
    }
    li->block_length = a->block_length;
    li->block_mass = a->block_mass;
    li->spring_stiffness = a->spring.fitted ? a->spring.rate : 0;
    li->trip = r->trip_distance;
    li->wire_upper = a->parts.upper.length;
    li->wire_lower = a->parts.lower.length;
    li->counterweight = a->cw_mass; /* one figure: the one to order */
    li->counterweight_order = NAN;
    li->lab_force_upper = cd->lab.f.upper;
    li->lab_force_lower = cd->lab.f.lower;
    li->wire_spring_upper = a->upper_spring.fitted ? a->upper_spring.loaded_length : 0;
    li->wire_spring_lower = a->lower_spring.fitted ? a->lower_spring.loaded_length : 0;
    li->sheave_wrap = a->parts.ok ? a->parts.sheave_wrap : NAN;
    li->sheave_load = a->parts.ok ? a->parts.sheave_load : NAN;
}

/* The wires as drawn and bought, and their in-series springs, from the geometry g. */
static void assembly_wires(const struct layout_geom *g, struct assembly *a)
{
    struct rig_parts *p = &a->parts;
    struct rig_wire *w[2] = {&p->upper, &p->lower};
    struct assembly_spring *s[2] = {&a->upper_spring, &a->lower_spring};
    double drawn[2], room[2];
    int k;

    layout_geom_wires(g, &drawn[0], &drawn[1]);
    layout_geom_spring_room(g, &room[0], &room[1]);
    a->wire_upper_drawn = drawn[0];
    a->wire_lower_drawn = drawn[1];
    for (k = 0; k < 2; k++) {
        w[k]->length = rope_to_buy(drawn[k], a->allowance);
        /* the rope in the load path is the drawn route; the rest is spooled */
        w[k]->rope_k = rig_rope_stiffness(p->rope_diameter, p->rope_fill, p->rope_modulus,
                                          drawn[k]);
        w[k]->spring = rig_series_spring(w[k]->target, w[k]->rope_k);
        if (isfinite(w[k]->spring)) {
            spring_size(w[k]->spring, w[k]->tension, 0, INFINITY, room[k], s[k]);
            s[k]->tackle = spring_tackle(s[k]);
        } else
            memset(s[k], 0, sizeof *s[k]);
    }
}

int assembly_build(const struct scale_result *r, size_t cand, size_t chain, struct assembly *a)
{
    const struct scale_candidate *cd;
    const struct scale_chain *ch;
    struct layout_input li;
    struct layout_geom g;
    double drift;

    memset(a, 0, sizeof *a);
    if (cand >= r->ncand || chain >= r->nchain || r->profile_n < 2 ||
        rig_parts(r, cand, chain, &a->parts) < 0)
        return -1;
    cd = &r->cand[cand];
    ch = &cd->chain[chain];
    a->cand = cand;
    a->chain = chain;
    a->field_pipe = cd->pipe.name;
    a->chain_pipe = r->chain_pipe[chain].name;
    a->chain_od = r->chain_pipe[chain].od;
    a->block_od = ch->block_od;
    a->chain_buy = ch->buy_length;
    a->nblock = ch->blocks;
    a->block_length = ch->block_length;
    a->block_mass = ch->block_mass;
    a->nspring = ch->springs;
    a->cw_spreadsheet = cd->lab.counterweight;
    a->cw_rig = isfinite(a->parts.cw_mass);
    a->cw_mass = a->cw_rig ? a->parts.cw_mass : cd->lab.counterweight;
    a->cw_capstan = a->cw_rig ? a->parts.capstan : 1;
    a->reading = a->parts.upper.tension;
    a->allowance = ch->wire_allowance >= 0 ? ch->wire_allowance : 0;
    drift = r->casing_drift > 0 ? r->casing_drift : r->casing_id;
    if (ch->springs > 0)
        spring_size(ch->spring_stiffness, fmax(cd->lab.f.upper, a->reading), ch->spring_length,
                    drift - 2 * ASSEMBLY_COIL_GAP, INFINITY, &a->spring);
    memset(&li, 0, sizeof li);
    assembly_layout_input(r, a, &li);
    if (layout_geom_build(&g, &li) < 0)
        return -1;
    assembly_wires(&g, a);
    layout_geom_free(&g);
    a->ok = 1;
    return 0;
}

void assembly_size_wires(struct scale_result *r)
{
    struct assembly a;
    size_t i, k;

    for (i = 0; i < r->ncand; i++)
        for (k = 0; k < r->nchain; k++)
            if (assembly_build(r, i, k, &a) == 0) {
                r->cand[i].chain[k].wire_upper_length = a.parts.upper.length;
                r->cand[i].chain[k].wire_lower_length = a.parts.lower.length;
            }
}
