#pragma once
// The second tree of `--compare` (tree_compare.hpp) drawn over the first, in its own style: every
// ray as a dashed orange line, hit points as hollow rings that face the viewer, and the first ray
// that differs from the first tree as a thick, bright, solid line. The first tree keeps the
// colours of its kinds (drawing.hpp), so where the trees agree the dashes lie on the solid line
// and where they part the dashes go their own way. VTK inside compare_layer.cpp only.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drawing.hpp"
#include "tree_compare.hpp"

class vtkRenderer;

namespace raystep::inspect {

namespace palette {
inline const Color kCompare{1.00, 0.50, 0.00};         // orange: the second tree's rays and hits
inline const Color kCompareBlocked{0.62, 0.30, 0.00};  // dark orange: its feelers to a blocker
inline const Color kCompareFirst{1.00, 0.75, 0.45};    // light orange: its first differing ray
}  // namespace palette

// Segments cut into dashes: about `period` world units per dash and gap (whole periods, at least
// three per segment), the dash taking `duty` of each. Line cells, with cell "colors".
vtkSmartPointer<vtkPolyData> dashed_lines(const std::vector<Segment>& segments, double period,
                                          double duty);

struct LegendEntry {
  vtkSmartPointer<vtkPolyData> symbol;
  std::string label;
  Color color;
};

class CompareOverlay {
 public:
  // `first_name` names the first tree in the legend.
  CompareOverlay(const Comparison& comparison, const std::string& first_name);
  ~CompareOverlay();

  // The halo of the first differing ray goes under the first tree's rays (added before them), so
  // that both stay visible where they coincide; the dashes and rings go over them (added after).
  void add_under(vtkRenderer* renderer);
  void add_over(vtkRenderer* renderer);

  // Redraws the second tree with the first tree's filter and lengths; `active` is false when the
  // window shows another pixel than the compared one (then nothing is drawn). `ring` is the hit
  // rings' radius in world units.
  void update(const Scene& scene, const Filter& filter, const Lengths& lengths, double ring,
              bool active);
  void set_visibility(bool rays, bool hits);

  // What is drawn (undashed, for fitting the view and for --print-screen).
  const Drawing& drawing() const;
  // The first differing ray, when there is one and it is drawn.
  std::optional<NodeRef> highlighted() const;
  std::vector<LegendEntry> legend_entries() const;
  // The panel's lines about the comparison.
  std::string summary() const;

  struct Parts;

 private:
  std::unique_ptr<Parts> parts_;
};

}  // namespace raystep::inspect
