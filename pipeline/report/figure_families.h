// The figures of a report, family by family (one file each). Each returns
// its figures for the scene or the campaign, or, when the data were not
// computed, a figure that says which output to add.
#pragma once

#include <string>
#include <vector>

#include "pipeline/report/figure.h"

namespace ppipe::report {

// run_figures.cpp: the LAMMPS stages' time series and final contacts
// (run.h5): Figs. 4.2, 4.3 / A.5, 4.6, A.3-A.4.
std::vector<Figure> run_figures(ReportSource& source, const SceneInfo& scene);
// adhesion_figures.cpp: the contact classes at every check of adhesion
// (run.h5): Figs. 4.4, 4.5, 4.7b.
std::vector<Figure> adhesion_figures(ReportSource& source, const SceneInfo& scene);
// sample_figures.cpp: the sampled diameters (sample.h5), Fig. 4.1.
std::vector<Figure> sample_figures(ReportSource& source, const SceneInfo& scene);
// contact_figures.cpp: coordination matrix and contact numbers, Figs. 4.8, 4.7a.
std::vector<Figure> contact_figures(ReportSource& source, const SceneInfo& scene);
// structure_figures.cpp: local packing fraction and content uniformity,
// Figs. 4.16-4.17, C.1-C.9.
std::vector<Figure> structure_figures(ReportSource& source, const SceneInfo& scene);
// master_curve_figures.cpp: e_i and s_e,i against A_i^(2), A_i^(3), Figs. 4.10-4.11.
std::vector<Figure> master_curve_figures(ReportSource& source,
                                         const std::vector<const SceneInfo*>& scenes);
// How one scene's curve is drawn: its colour class (0, 1, ...; scenes of
// one class alike) and its legend entry (empty: none).
struct CurveSeries {
  int colour = 0;
  std::string title;
};
// The same for any set of scenes: figure `name` in section `group`, scene
// s drawn as series[s].
Figure master_curve_figure(ReportSource& source, const std::vector<const SceneInfo*>& scenes,
                           const std::string& name, const std::string& group,
                           const std::vector<CurveSeries>& series);
// group_figures.cpp: per packing group (the replicates of one sweep point,
// the group of stage ensemble): the master curves of its replicates and
// the content uniformity over them, Figs. 4.10-4.11, 4.16-4.17.
std::vector<Figure> group_figures(ReportSource& source, const std::vector<const SceneInfo*>& members);
// structure_figures.cpp: the content uniformity of a packing group, the
// replicates' mean curves and the range of the shells' COV.
Figure group_uniformity_figure(ReportSource& source, const std::vector<const SceneInfo*>& members,
                               const std::string& name, const std::string& group,
                               const std::string& shows);
// sweep_figures.cpp: ensemble means with their intervals against each swept parameter.
std::vector<Figure> sweep_figures(ReportSource& source);
// variability_figures.cpp: sigma_phi against N and beyond, Figs. 4.13-4.15, C.10-C.12.
std::vector<Figure> variability_figures(ReportSource& source);
// lmpm_fit_figures.cpp: simulations against the LMPM, Fig. 4.12.
std::vector<Figure> lmpm_fit_figures(ReportSource& source);

}  // namespace ppipe::report
