/*
 * ssi host: `ssi models [NAME]`, the declared models (derive/models/) as
 * the build knows them: per model its file, description, structure and
 * eliminated DOFs, elements with their laws, inputs with default and range
 * (the options of `ssi <command> --model NAME`), named outputs and sigma
 * lines.  Everything printed is read from the generated model tables.
 */
#include <stdio.h>
#include <string.h>

#include "declared_cli.h"
#include "options.h"
#include "output.h"

static void print_model(const ssi_dmodel *m)
{
    char range[160], def[40];
    int i, k;
    static const char *const kinds[] = {"amp", "phase", "ductility"};

    printf("%s: %s\n  file: %s\n  structure DOFs:", m->base.name, m->base.description, m->source);
    for (i = 0; i < m->ns; ++i)
        printf(" %s", m->dof_names[m->structure[i]]);
    fputs("\n  eliminated DOFs:", stdout);
    for (i = 0, k = 0; i < m->nf; ++i) {
        int s, kept = 0;
        for (s = 0; s < m->ns; ++s)
            kept |= m->structure[s] == i;
        if (!kept) {
            printf(" %s%s", m->dof_names[i], m->massless != NULL && m->massless[i] ? " (massless)" : "");
            k++;
        }
    }
    if (k == 0)
        fputs(" none", stdout);
    fputs("\n  elements:", stdout);
    for (i = 0; i < m->base.ne; ++i)
        printf(" %s (%s)", m->element_names[i], m->law_names != NULL ? m->law_names[i] : "?");
    if (m->base.ne == 0)
        fputs(" none", stdout);
    puts("\n  inputs (option, default, range):");
    for (i = 0; i < m->n_in; ++i) {
        ssi_dm_cli_format_range(range, sizeof range, m, i);
        ssi_opt_format_double(def, sizeof def, m->inputs[i].def);
        printf("    --%-26s %-20s %-18s %s\n", m->inputs[i].name, def, range, m->inputs[i].doc);
    }
    puts("  outputs:");
    for (i = 0; i < m->nout; ++i)
        printf("    %-8s %-9s %s\n", m->outputs[i].name,
               m->outputs[i].kind >= 0 && m->outputs[i].kind < 3 ? kinds[m->outputs[i].kind] : "?",
               m->outputs[i].doc);
    if (m->nsigmas > 0) {
        puts("  sigma lines (ssi sigma --model):");
        for (i = 0; i < m->nsigmas; ++i)
            printf("    %-8s %s\n", m->sigma_names[i], m->sigma_docs[i]);
    }
}

int ssi_dm_cmd_models(int argc, char **argv)
{
    int k;

    if (argc > 2) {
        ssi_opt_error("models: expected at most one model name, got %d arguments", argc - 1);
        return SSI_EXIT_USAGE;
    }
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {
        fputs("Usage: ssi models [NAME]\n"
              "The declared models (derive/models/), or model NAME: file, DOFs, elements,\n"
              "inputs with default and valid range (the options of `ssi <command> --model\n"
              "NAME`), named outputs and sigma lines.\n", stdout);
        return SSI_EXIT_OK;
    }
    if (argc == 2) {
        const ssi_dmodel *m = ssi_dm_cli_find(argv[1]);
        if (m == NULL)
            return SSI_EXIT_USAGE;
        print_model(m);
        return SSI_EXIT_OK;
    }
    for (k = 0; k < ssi_dmodel_count; ++k) {
        if (k)
            putchar('\n');
        print_model(ssi_dmodels[k]);
    }
    return SSI_EXIT_OK;
}
