/*
 * The C-47 sizing case of thesis Appendix D as plain numbers, shared by the
 * scale and check unit tests: pipes (Table 4), the chord forces the drag
 * module reproduces (Appendix D "Original elastic force"), the survey
 * build-up and the printed lab numbers.
 */
#ifndef BENDRIG_TEST_SCALE_C47_H
#define BENDRIG_TEST_SCALE_C47_H

#include <stdio.h>
#include <string.h>

#include "angle.h"
#include "scale.h"

#define IN 0.0254
#define PPF 1.488164 /* lb/ft -> kg/m, exact enough (doc/validation.md, Sizing) */

/* Thesis Table 4 / Appendix D "DP data": OD, ID [in], ppf.  The 4 in entry
   carries the API ID 3.476 in (issue 4: the thesis's 3.478 is a typo; its
   own 1984 mm2 area matches 3.476). */
static const double dp[5][3] = {
    {2.375, 1.995, 4.85}, {2.875, 2.441, 6.85}, {3.5, 2.992, 9.50},
    {4.0, 3.476, 11.85},  {4.5, 3.958, 13.75},
};
static const char *const names[5] = {"2-3/8 DP 4.85", "2-7/8 DP 6.85", "3-1/2 DP 9.50",
                                     "4 DP 11.85", "4-1/2 DP 13.75"};

/* Appendix D "Original elastic force" (chord method; drag module reproduces
   them, issue 3): upper and lower [N], normal [N]. */
static const double f_upper[5] = {132340, 186780, 259182, 323153, 375026};
static const double f_lower[5] = {92568, 130646, 181289, 226035, 262318};
static const double f_normal[5] = {-90265, -127396, -176780, -220412, -255793};

/* Appendix D printed lab numbers. */
static const double lab_upper[5] = {1981, 2796, 3880, 4838, 5614};
static const double lab_lower[5] = {1386, 1956, 2714, 3384, 3927};
static const double lab_normal[5] = {-1351, -1907, -2646, -3300, -3829};
static const double cw[5] = {141, 200, 277, 345, 401};
static const double k_field[5] = {277310, 385006, 550338, 653423, 764742};
static const double k_lab[5] = {4151, 5764, 8239, 9782, 11448};
static const double w_field[5] = {4821, 6809, 9443, 11779, 13667};
static const double w_lab[5] = {72.17, 101.93, 141.36, 176.33, 204.60};
/* Appendix D equivalent-length rows ("2-3/8" 2-7/8" 3-1/2" 4" 4-1/2""). */
static const double eq[5][5] = {
    {10.0, 7.1, 5.1, 4.1, 3.5},    {14.1, 10.0, 7.2, 5.8, 5.0},    {19.6, 13.9, 10.0, 8.0, 6.9},
    {24.4, 17.3, 12.5, 10.0, 8.6}, {28.4, 20.1, 14.5, 11.6, 10.0},
};

/* The C-47 survey build-up (designs/c47-buildup-survey.csv), MD and inclination. */
static const double c47_md[] = {740.5,  777.0,  804.5,  832.2,  859.9,  886.5,  914.4,
                                941.5,  969.5,  996.7,  1024.7, 1052.2, 1079.8, 1106.2,
                                1133.7, 1161.4, 1189.0, 1215.4, 1243.8, 1271.3, 1298.5,
                                1326.1, 1353.6, 1381.2, 1408.5};
static const double c47_inc[] = {12.9, 15.7, 18.4, 20.8, 22.9, 25.1, 26.9, 29.4, 31.6,
                                 34.7, 36.5, 35.1, 35.2, 35.8, 37.9, 39.7, 42.0, 45.3,
                                 47.3, 49.7, 52.1, 54.9, 57.9, 58.7, 60.9};
#define C47_N (sizeof c47_md / sizeof c47_md[0])

static struct scale_pipe pipes[5];
static struct scale_forces forces[5];
static double lab_md[C47_N], lab_inc[C47_N];

/* The C-47 design of designs/c47-buildup.yaml as plain numbers. */
static void c47_input(struct scale_input *in)
{
    size_t i;

    memset(in, 0, sizeof *in);
    for (i = 0; i < 5; i++) {
        snprintf(pipes[i].name, sizeof pipes[i].name, "%s", names[i]);
        pipes[i].od = dp[i][0] * IN;
        pipes[i].id = dp[i][1] * IN;
        pipes[i].mass = dp[i][2] * PPF;
        forces[i].lower = f_lower[i];
        forces[i].upper = f_upper[i];
        forces[i].normal = f_normal[i];
    }
    for (i = 0; i < C47_N; i++) {
        lab_md[i] = (c47_md[i] - 740.5) / 66.8; /* doc/validation.md: Lab MD = (MD - 740.5)/66.8 */
        lab_inc[i] = c47_inc[i] * ANGLE_PI / 180;
    }
    in->section_length = 1408.5 - 740.5;
    in->lab_length = 10;
    in->trip_distance = 30;
    in->trip_velocity = 0.1;
    in->youngs_modulus = 220000e6;
    in->length_above = 740.5;
    in->length_below = 1829.5 + 1099.6;
    in->cw_gravity = 9.8;
    in->mech_advantage = 1;
    in->sheave_efficiency = 1;
    in->sheaves = 1;
    in->casing_od = 5 * IN;
    in->casing_id = 4.78 * IN;
    in->wireline_allowance = -1;
    in->profile_n = C47_N;
    in->profile_md = lab_md;
    in->profile_inc = lab_inc;
    in->ncand = 5;
    in->cand = pipes;
    in->forces = forces;
    in->nchain = 5;
    in->chain = pipes;
}

#endif
