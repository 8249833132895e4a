#include <deal.II/base/parameter_handler.h>

#include <fracas/initial_stress/model.h>
#include <fracas/laws/depth_stress.h>

#include <iomanip>

namespace fracas::initial_stress
{
  namespace Patterns = dealii::Patterns;

  /**
   * The paper's initial stress at depth z (doc/model.md, section 2):
   * lithostatic effective sigma_yy0, sigma_xy0 from the S ratio, sigma_xx0
   * from the angle psi of sigma_1 to the fault; prints D_c, R_0, L_c and
   * C_II^p.
   */
  class Depth : public Model
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Depth", "2000", Patterns::Double(1), "Depth z [m].");
      prm.declare_entry("S ratio",
                        "1.0",
                        Patterns::Double(-0.99),
                        "S = (tau_p - tau0) / (tau0 - tau_r) [-].");
      prm.declare_entry(
        "Angle of sigma_1",
        "60",
        Patterns::Double(0.1, 89.9),
        "Angle psi of the most compressive principal stress to the fault [deg].");
      prm.declare_entry("Static friction",
                        "0.6",
                        Patterns::Double(0),
                        "f_s of the main fault [-].");
      prm.declare_entry("Dynamic friction",
                        "0.2",
                        Patterns::Double(0),
                        "f_d of the main fault [-].");
      prm.declare_entry("Water density",
                        "1000",
                        Patterns::Double(0),
                        "rho_w, for the effective stress [kg/m^3].");
      prm.declare_entry("Gravity", "9.8", Patterns::Double(0), "g [m/s^2].");
      prm.declare_entry(
        "Fault fracture energy",
        "3e6",
        Patterns::Double(0),
        "G_IIC^f of the main fault, constant with depth [J/m^2].");
      prm.declare_entry(
        "Off-fault friction fracture energy",
        "1e4",
        Patterns::Double(0),
        "G^{f,off} of the friction on off-fault fractures, for D_c^off = 2 G^{f,off} / "
        "((f_s - f_d)(-sigma_yy0)) (the constant Dcoff) [J/m^2].");
      prm.declare_entry(
        "Closeness to failure",
        "0.4",
        Patterns::Double(1e-6, 1),
        "d_MC of the off-fault medium, for the shear cohesion C_II^p [-].");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      p.depth                 = prm.get_double("Depth");
      p.s_ratio               = prm.get_double("S ratio");
      p.psi_degrees           = prm.get_double("Angle of sigma_1");
      p.static_friction       = prm.get_double("Static friction");
      p.dynamic_friction      = prm.get_double("Dynamic friction");
      p.water_density         = prm.get_double("Water density");
      p.gravity               = prm.get_double("Gravity");
      p.fault_fracture_energy = prm.get_double("Fault fracture energy");
      p.closeness_to_failure  = prm.get_double("Closeness to failure");
      p.offfault_friction_energy =
        prm.get_double("Off-fault friction fracture energy");
    }

    void
    initialize(const core::Material &material) override
    {
      p.rock_density  = material.density;
      p.shear_modulus = material.mu();
      p.poisson_ratio = material.poisson_ratio();
      state           = laws::depth_state(p);
    }

    bool
    uniform() const override
    {
      return true;
    }

    std::array<double, 3>
    stress(double, double) const override
    {
      return {{state.sigma_xx, state.sigma_yy, state.sigma_xy}};
    }

    double
    process_zone_size() const override
    {
      return state.r0;
    }

    std::map<std::string, double>
    scene_constants() const override
    {
      return {{"R0", state.r0},
              {"Dc", state.critical_slip},
              {"Lc", state.griffith_length},
              {"LcPR", state.nucleation_length},
              {"fs", p.static_friction},
              {"fd", p.dynamic_friction},
              {"CIIp", state.shear_cohesion},
              {"Dcoff", state.offfault_critical_slip}};
    }

    void
    print(std::ostream &out) const override
    {
      Model::print(out);
      out << std::setprecision(4) << "Depth model: z = " << p.depth
          << " m, S = " << p.s_ratio << ": D_c = " << state.critical_slip
          << " m, R_0 = " << state.r0
          << " m, L_c = (1+nu)/pi (tau_p-tau_r) mu D_c/(tau0-tau_r)^2 = "
          << state.nucleation_length
          << " m (Griffith 4 mu G/(pi (1-nu)(tau0-tau_r)^2) = "
          << state.griffith_length
          << " m), C_II^p = " << state.shear_cohesion / 1e6
          << " MPa, D_c^off = " << state.offfault_critical_slip << " m\n";
    }

  private:
    laws::DepthParameters p;
    laws::DepthState      state;
  };

  FRACAS_REGISTER_INITIAL_STRESS(
    Depth,
    "depth",
    "The paper's stress at depth z (doc/model.md 2): sigma_yy0 = -(rho - rho_w) g z, "
    "sigma_xy0 from S, sigma_xx0 from psi; prints D_c, R_0, L_c, C_II^p. The .prm's "
    "expressions may use its constants R0 (R_0), Dc (D_c), Lc (the Griffith length), "
    "LcPR (the Palmer-Rice L_c), fs, fd, CIIp (C_II^p), Dcoff (D_c^off) [SI].")
} // namespace fracas::initial_stress
