/*
 * The report's Monte Carlo section: the design's
 * report.monte_carlo study (mcstudy.h), drawn, never computed here: what was
 * sampled and how often the held pair passes, a table of the summaries
 * (the design's value, mean, SD, 5/50/95 % quantiles) and two histograms,
 * the lab upper force with the design's value marked and the peak hookload
 * error of the rig scaled back per similarity law.
 */
#ifndef BENDRIG_REPORT_MC_H
#define BENDRIG_REPORT_MC_H

struct job;
struct page_doc;

/* Draw the section (a numbered level-1 heading and its content); nothing without j->mc. */
void report_mc(struct page_doc *doc, const struct job *j);

#endif
