/*
 * The report's section "Does the rig reproduce the field?": the
 * verification runs of the job (verify.h) drawn, never computed here.
 */
#ifndef BENDRIG_REPORT_VERIFY_H
#define BENDRIG_REPORT_VERIFY_H

struct job;
struct page_doc;

/*
 * Draw, under the section heading the caller started: what was run, the
 * overlay of the field HKL and the lab HKL scaled back under each law
 * against field time (the whole trip and its start), the fidelity table,
 * the rig model's predicted reading against its target, and one sentence
 * on which law reproduces the field and what it costs.  Nothing when the
 * job verified no law.
 */
void report_verify(struct page_doc *doc, const struct job *rd);

#endif
