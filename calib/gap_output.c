/* `plyform gap --out DIR`: stable CSV tables and PNG plots of a diagnosis.
 *   where.csv     condition, phase_lo, phase_hi, n, bias, rmse, noise,
 *                 rmse_over_noise, autocorrelation (the base on its data)
 *   effects.csv   effect, rung, props, rmse_heldout, shrink, shrink_lo,
 *                 shrink_hi, fraction_removed, delta_aic, delta_bic,
 *                 identifiable, stable, verdict, label (short: a combination
 *                 is "+ what it adds")
 *   regimes.csv   effect, condition, phase_lo, phase_hi, rmse_ref, rmse_effect,
 *                 shrink, shrink_lo, shrink_hi, verdict (against the model
 *                 the effect was judged against; effects that were reached)
 *   heldout.csv   curve, condition, x, data, base, top (the top of the ladder)
 *   where.png     RMSE over noise per regime; effects.png the shrinks with
 *                 their intervals; heldout.png data against base and top;
 *                 summary.png the held-out gap per regime before and after
 *                 the accepted effects, over the noise band.
 * With the JSON summary they are one output set (driver/io/atomic.h): all
 * written or none, and a DIR that did not exist appears only with them. */
#include "calib/gap_int.h"

#include "driver/io/csv_write.h"
#include "driver/io/errbuf.h"
#include "driver/io/plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* Text cells may not hold commas; the plan's names may. */
static void no_commas(char *s)
{
    for (; *s; s++)
        *s = *s == ',' ? ';' : *s;
}

/* DIR/name, as every file of the set is opened and looked up. */
static const char *in_dir(char path[1100], const char *dir, const char *name)
{
    snprintf(path, 1100, "%s/%s", dir, name);
    return path;
}

static int write_where(const pf_gap_state *g, pf_outset *s, const char *dir, char *err,
                       size_t errlen)
{
    static const char *const cols[] = {"condition", "phase_lo", "phase_hi", "n", "bias", "rmse",
                                       "noise", "rmse_over_noise", "autocorrelation"};
    char path[1100];
    pf_csv *c = pf_csv_open_in(s, in_dir(path, dir, "where.csv"), err, errlen);
    if (!c)
        return -1;
    pf_csv_comment(c, "plyform gap: the base fitted to every curve, per condition and phase");
    pf_csv_header(c, 9, cols);
    for (int i = 0; i < g->nreg; i++) {
        const pf_gap_regime *q = &g->reg[i];
        double v[9] = {q->cond, q->lo, q->hi, q->n, q->bias, q->rmse, q->noise,
                       q->rmse / q->noise, q->autocorr};
        for (int k = 0; k < 9; k++)
            v[k] = isfinite(v[k]) ? v[k] : 0.0;   /* undefined (no replicates): 0 */
        pf_csv_row(c, 9, v);
    }
    return pf_csv_commit(c, err, errlen);
}

static int write_effects(const pf_gap_state *g, pf_outset *s, const char *dir, char *err,
                         size_t errlen)
{
    static const char *const cols[] = {"effect", "rung", "props", "rmse_heldout", "shrink",
                                       "shrink_lo", "shrink_hi", "fraction_removed",
                                       "delta_aic", "delta_bic", "identifiable", "stable",
                                       "verdict", "label"};
    char path[1100], name[128], verdict[48], label[40];
    pf_csv *c = pf_csv_open_in(s, in_dir(path, dir, "effects.csv"), err, errlen);
    if (!c)
        return -1;
    pf_csv_comment(c, "plyform gap: every effect of the plan, in plan order");
    pf_csv_header(c, 14, cols);
    for (int i = 0; i < g->neff; i++) {
        const pf_gap_effect *e = &g->ge[i];
        const pf_gap_model *m = &g->plan->effects[i];
        snprintf(name, sizeof name, "%s", m->name);
        snprintf(label, sizeof label, m->adds[0] ? "+ %.36s" : "%.38s", m->adds[0] ? m->adds : m->name);
        snprintf(verdict, sizeof verdict, "%s", e->verdict);
        no_commas(name);
        no_commas(label);
        const char *text[14] = {name, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                                NULL, NULL, verdict, label};
        double v[14] = {0, e->rung, g->eff[i].nparams, g->eff[i].rmse, e->shrink, e->lo, e->hi,
                        e->fraction, g->eff[i].aic - g->base.aic, g->eff[i].bic - g->base.bic,
                        g->eff[i].identifiable, g->eff[i].stable, 0, 0};
        for (int k = 1; k < 12; k++)
            v[k] = isfinite(v[k]) ? v[k] : 0.0;
        pf_csv_row_mixed(c, 14, text, v);
    }
    return pf_csv_commit(c, err, errlen);
}

static int write_regimes(const pf_gap_state *g, pf_outset *s, const char *dir, char *err,
                         size_t errlen)
{
    static const char *const cols[] = {"effect", "condition", "phase_lo", "phase_hi",
                                       "rmse_ref", "rmse_effect", "shrink", "shrink_lo",
                                       "shrink_hi", "verdict"};
    char path[1100], name[128], verdict[16];
    pf_csv *c = pf_csv_open_in(s, in_dir(path, dir, "regimes.csv"), err, errlen);
    if (!c)
        return -1;
    pf_csv_comment(c, "plyform gap: each effect's held-out shrink per regime, with its "
                      "interval");
    pf_csv_header(c, 10, cols);
    for (int i = 0; i < g->neff; i++)
        for (int r = 0; g->ge[i].rung > 0 && r < g->nhreg; r++) {
            const pf_gap_regime *q = &g->hreg[r];
            const pf_gap_interval *v = &g->ge[i].regime[r];
            const pf_gap_fitted *ref = g->ge[i].ref < 0 ? &g->base : &g->eff[g->ge[i].ref];
            snprintf(name, sizeof name, "%s", g->plan->effects[i].name);
            no_commas(name);
            snprintf(verdict, sizeof verdict, "%s", v->verdict);
            const char *text[10] = {name, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                                    verdict};
            double x[10] = {0, q->cond, q->lo, q->hi,
                            pf_gap_regime_rmse(ref, q), pf_gap_regime_rmse(&g->eff[i], q), v->shrink,
                            v->lo, v->hi, 0};
            for (int k = 1; k < 9; k++)
                x[k] = isfinite(x[k]) ? x[k] : 0.0;
            pf_csv_row_mixed(c, 10, text, x);
        }
    return pf_csv_commit(c, err, errlen);
}

static int write_heldout(const pf_gap_state *g, pf_outset *s, const char *dir, char *err,
                         size_t errlen)
{
    static const char *const cols[] = {"curve", "condition", "x", "data", "base", "top"};
    char path[1100];
    pf_csv *c = pf_csv_open_in(s, in_dir(path, dir, "heldout.csv"), err, errlen);
    if (!c)
        return -1;
    const pf_gap_fitted *top = g->nladder ? &g->eff[g->ladder[g->nladder - 1]] : &g->base;
    pf_csv_comment(c, "plyform gap: held-out predictions of the base and of the top of the "
                      "ladder");
    pf_csv_header(c, 6, cols);
    for (int k = 0; k < g->base.hc->ncurves; k++) {
        const pf_curve *cv = &g->base.hc->c[k];
        for (int i = 0; i < cv->n; i++) {
            const char *text[6] = {cv->id};
            double v[6] = {0, cv->cond[g->base.hc->hold], cv->x[i], cv->y[i],
                           g->base.pred[k][i], top->pred[k][i]};
            pf_csv_row_mixed(c, 6, text, v);
        }
    }
    return pf_csv_commit(c, err, errlen);
}

/* The temporaries of where/effects/heldout .csv (in) and .png (out, made
 * here), and of summary.png (out[3], drawn from inline data); effects only
 * with effects to draw (gnuplot fails on no data).  0, or -1 with a
 * message. */
static int plot_files(const pf_gap_state *g, pf_outset *s, const char *dir, const char *in[4],
                      const char *out[4], char *err, size_t errlen)
{
    static const char *const names[4] = {"where", "effects", "heldout", "summary"};
    for (int k = 0; k < 4; k++) {
        if (k == 1 && g->neff == 0)
            continue;
        char path[1100], file[32];
        snprintf(file, sizeof file, "%s.png", names[k]);
        pf_outfile *f = pf_outset_reserve(s, in_dir(path, dir, file), err, errlen);
        if (!f)
            return -1;
        out[k] = pf_outfile_now(f);
        snprintf(file, sizeof file, "%s.csv", names[k]);
        in[k] = k < 3 ? pf_outset_now(s, in_dir(path, dir, file)) : NULL;
    }
    return 0;
}

/* The ladder's effects, "none" when no effect was accepted. */
static void ladder_text(const pf_gap_state *g, char *t, size_t n)
{
    size_t len = (size_t)snprintf(t, n, "%s", g->nladder ? "" : "none accepted");
    for (int k = 0; k < g->nladder && len < n; k++)
        len += (size_t)snprintf(t + len, n - len, "%s%s", k ? " + " : "",
                                g->plan->effects[g->ladder[k]].name);
}

/* Whether the plot names each regime's conditions: several values of the
 * held-out condition, or several tuples of the held-out curves. */
static int several_conditions(const pf_gap_state *g)
{
    return g->ncond > 1 || g->nhreg > g->plan->nedges - 1;
}

/* summary.png: per regime of the held-out data, the base's RMSE and the top
 * of the ladder's, over the noise there; the band below 2 is what the
 * report calls within the noise. */
static void summary_plot(FILE *p, const pf_gap_state *g, const char *png)
{
    char ladder[1024], label[300];
    ladder_text(g, ladder, sizeof ladder);
    fprintf(p, "reset\nset output ");
    pf_plot_quote(p, png, NULL);
    fprintf(p, "\n$R << EOD\n");
    for (int r = 0; r < g->nhreg; r++) {
        const pf_gap_regime *q = &g->hreg[r];
        if (several_conditions(g))
            snprintf(label, sizeof label, "%s/%g-%g", q->label, q->lo, q->hi);
        else
            snprintf(label, sizeof label, "%g-%g", q->lo, q->hi);
        /* numbers only, no blank: a data line's word, needing no quotes */
        fprintf(p, "%d %s %.10g %.10g\n", r, label, q->rmse / q->noise, g->hleft[r] / q->noise);
    }
    snprintf(label, sizeof label, "regime: %s%s", several_conditions(g) ? "condition / " : "",
             g->base.fc.model->x);
    fprintf(p, "EOD\nset title 'HOW FAR: the held-out gap per regime, before and after the "
               "accepted effects'\nset grid ytics\nset key outside top center horizontal\n"
               "set ylabel 'held-out RMSE / noise (replicate scatter)'\nset xlabel ");
    pf_plot_quote(p, label, NULL);
    fprintf(p, "\nset yrange [0:*]\nset xrange [-0.6:%g]\nset style fill solid 0.8\n"
               "set boxwidth 0.35\nset xtics rotate by -30\nplot 2 with filledcurves y1=0 "
               "fc rgb '#d9f0d3' title 'within twice the noise', $R using ($1-0.19):3:xtic(2) "
               "with boxes lc rgb '#969696' title 'base', $R using ($1+0.19):4 with boxes "
               "lc rgb '#2171b5' title ", g->nhreg - 0.4);
    pf_plot_quote(p, "after: ", ladder);
    fprintf(p, "\n");
}

static int plots(const pf_gap_state *g, pf_outset *s, const char *dir, char *err,
                 size_t errlen)
{
    const char *in[4], *out[4];
    if (!pf_plot_available())
        return 0;
    if (plot_files(g, s, dir, in, out, err, errlen))
        return -1;
    FILE *p = popen("gnuplot 2>/dev/null", "w");
    if (!p) {
        pf_errbuf(err, errlen, "%s: cannot run gnuplot for the plots: %s", dir,
                  strerror(errno));
        return -1;
    }
    /* columnhead: the header line is not a data row (it shifted the 0:... plots by one) */
    fprintf(p, "set terminal pngcairo size 1000,600 noenhanced\nset datafile separator ','\n"
               "set key autotitle columnhead\nset grid\nset key top left\n");
    fprintf(p, "set output ");
    pf_plot_quote(p, out[0], NULL);
    fprintf(p, "\nset title 'WHERE: base RMSE over the noise per regime (2 = gap)'\n"
               "set style data histograms\nset style fill solid 0.6\n"
               "set xtics rotate by -40\nset ylabel 'RMSE / noise'\nset yrange [0:*]\nplot ");
    pf_plot_quote(p, in[0], NULL);
    fprintf(p, " using 8:xtic(sprintf('%%g / %%g-%%g', $1, $2, $3)) "
               "title 'rmse/noise', 2 with lines lw 2 title 'gap threshold'\n");
    if (g->neff > 0) {
        fprintf(p, "set output ");
        pf_plot_quote(p, out[1], NULL);
        fprintf(p, "\nset title 'WHICH: held-out shrink with 90%% intervals (1 = no gain)'\n"
                   "unset style\nset style data points\nset ylabel 'shrink'\n"
                   "set xrange [-0.5:%g]\nunset key\nplot ", g->neff - 0.5);
        pf_plot_quote(p, in[1], NULL);
        fprintf(p, " using 0:5:6:7:xtic(14) with yerrorbars pt 7 ps 1.5 "
                   "title 'shrink', 1 with lines dt 2 title ''\n");
    }
    fprintf(p, "unset xrange\nunset yrange\nset key top left\nset xtics norotate\n"
               "set output ");
    pf_plot_quote(p, out[2], NULL);
    fprintf(p, "\nset title 'HOW FAR: held-out data, base and top of the ladder'\n"
               "set xlabel 'x'\nset ylabel 'response'\nplot ");
    pf_plot_quote(p, in[2], NULL);
    fprintf(p, " using 3:4 with points pt 7 ps 0.3 title 'data', "
               "'' using 3:5 with points pt 1 ps 0.3 title 'base', "
               "'' using 3:6 with points pt 2 ps 0.3 title 'top of the ladder'\n");
    summary_plot(p, g, out[3]);
    if (pclose(p) == 0)
        return 0;
    pf_errbuf(err, errlen, "%s: gnuplot failed drawing the plots", dir);
    return -1;
}

int pf_gap_write(const pf_gap_state *g, const char *json, const char *dir, char *err,
                 size_t errlen)
{
    pf_outset *s = pf_outset_new(err, errlen);
    if (!s)
        return -1;
    pf_json j;
    pf_json_init(&j);
    if (json)
        pf_gap_json(g, &j);
    int rc = json ? pf_json_put(&j, s, json, err, errlen) : 0;
    pf_json_free(&j);
    if (rc == 0 && dir)
        rc = pf_outset_folder(s, dir, err, errlen) || write_where(g, s, dir, err, errlen) ||
             write_effects(g, s, dir, err, errlen) || write_regimes(g, s, dir, err, errlen) ||
             write_heldout(g, s, dir, err, errlen) || plots(g, s, dir, err, errlen) ? -1 : 0;
    if (rc) {
        pf_outset_discard(s);
        return -1;
    }
    return pf_outset_commit(s, err, errlen);
}
