/*
 * The report's section on the bent pipe as the shop makes it: the bend
 * schedule of the job (bend.h), the bending method of each bend, the
 * bending tolerance and each bend's sensitivity, and with lab.as_built the
 * pipe as built beside the pipe as designed.  Drawn, never computed here.
 */
#ifndef BENDRIG_REPORT_BEND_H
#define BENDRIG_REPORT_BEND_H

struct job;
struct layout_input;
struct page_doc;

/* The schedule and its tolerance for the rig sheet (li's bend fields; NULL without JOB_BEND). */
void report_bend_layout(const struct job *rd, struct layout_input *li);

/* On page 1: one sentence that the rig has the bent pipe as built (lab.as_built); nothing
   without one. */
void report_bend_note(struct page_doc *doc, const struct job *rd);

/* Draw the section (its own heading); nothing when the job has no schedule (JOB_BEND). */
void report_bend(struct page_doc *doc, const struct job *rd);

#endif
