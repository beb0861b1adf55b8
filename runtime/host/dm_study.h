/*
 * ssi host: `ssi study --model NAME` for any declared model (dm_study.c).
 */
#ifndef SSI_DM_STUDY_H
#define SSI_DM_STUDY_H

/* The command; returns its exit status (options.h). */
int ssi_dm_cmd_study(const char *model, int argc, char **argv);

#endif
