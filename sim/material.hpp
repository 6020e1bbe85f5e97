#pragma once
// Isotropic material of docs/method.md section 2 with Table 1's parameter names.
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fracture::sim {

class ToughnessField;  // sim/toughness_field.hpp

// The elastic law (docs/method.md section 2). Both take the same Lame constants and
// agree to first order in the strain (the same rest stiffness, so the same wave speeds
// and stable step):
// - StVenantKirchhoff: the paper's, W = lambda/2 tr(E)^2 + mu E:E. It loses its
//   resistance under strong compression (a tet pressed flat has zero restoring force).
// - StableNeoHookean: Smith, de Goes and Kim 2018, in the form
//   W = mu/2 (tr(F^T F) - 3) - mu (J - 1) + lambda'/2 (J - 1)^2, lambda' = lambda + mu,
//   J = det F: defined for any F, pushes a flat or inverted tet back to J = 1.
enum class ElasticModel { StVenantKirchhoff, StableNeoHookean };
const char* elasticModelName(ElasticModel model);  // the scene's spelling: stvk, stable_neo_hookean

struct Material {
  std::string name;
  ElasticModel model = ElasticModel::StVenantKirchhoff;
  double lambda = 0;     // first Lame constant, N/m^2
  double mu = 0;         // shear modulus, N/m^2
  double phi = 0;        // viscous counterpart of lambda, N s/m^2
  double psi = 0;        // viscous counterpart of mu, N s/m^2
  double density = 0;    // rho, kg/m^3
  // How hard it is to break: at most one of the three is finite (all infinite: the
  // material cannot break and pays nothing for fracture). Each node's threshold on the
  // separation tensor's largest eigenvalue follows from it (sim/fracture_threshold.hpp):
  // tau, N: the paper's, the same at every node, so a finer mesh is tougher;
  double toughness = std::numeric_limits<double>::infinity();
  // sigma_c, Pa: a tensile strength, tau_n = sigma_c A_n (mesh-objective);
  double strength = std::numeric_limits<double>::infinity();
  // G_c, J/m^2: a fracture energy per crack area, through Griffith's relation.
  double fractureEnergy = std::numeric_limits<double>::infinity();
  // A factor on each node's threshold that varies through the body (null: none).
  std::shared_ptr<const ToughnessField> toughnessField;

  bool breakable() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return toughness < inf || strength < inf || fractureEnergy < inf;
  }
  // Dilatational (P-wave) modulus lambda + 2 mu; c = sqrt(pWaveModulus / rho).
  double pWaveModulus() const { return lambda + 2 * mu; }
  double dilatationalWaveSpeed() const;
  double youngsModulus() const;
  double poissonRatio() const;
  // Ratio of viscous to elastic moduli, s: the largest of the shear, bulk and
  // dilatational ratios, so that a mode of angular frequency w has damping ratio
  // at most w * dampingTime() / 2 (used for the damped stable step).
  double dampingTime() const;

  static Material fromYoungPoisson(double youngs, double poisson);
};

// The materials of one body, indexed by TetMesh::materialIndex (element e has material
// materials[mesh.elementMaterial(e)]): index 0 is the body's own material, 1.. the ones
// its regions name (sim/body.hpp). A view: it refers to, and must not outlive, the
// materials it was made from. A lone Material converts to a one-material view, so code
// that knows one material passes it as before.
class Materials {
public:
  Materials(const Material& only) : first_(&only) {}  // NOLINT: implicit on purpose
  Materials(const Material& first, const std::vector<Material>& more) : first_(&first), more_(&more) {}
  std::size_t size() const { return 1 + (more_ ? more_->size() : 0); }
  bool single() const { return size() == 1; }
  // A one-material view answers every index with its material.
  const Material& operator[](std::size_t i) const { return i == 0 || !more_ ? *first_ : (*more_)[i - 1]; }
  // Body-wide summaries (the largest or any over the materials).
  bool anyBreakable() const;
  bool anyViscous() const;
  double maxDampingTime() const;
  double maxPWaveModulus() const;
  double maxImpedance() const;  // rho c, kg/(m^2 s)

private:
  const Material* first_;
  const std::vector<Material>* more_ = nullptr;
};

}  // namespace fracture::sim
