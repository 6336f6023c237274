"""Every effect spoutbed knows, declared once with its equation and source.

An effect's parameters are declared once, on the engine's dataclass field (meshes.parameter_fields:
default, unit, doc, rule); ``declared_params`` reads them from there.

Seeds are the four source papers: 000 Rong & Zhan (2010), 001 the Fluent TFM/DEM
comparison of the Zhao (2008) slot bed, 002 the OpenFOAM/CFDEM comparison, 003 Vila et al.
"""
from coupling import params as cp
from dem import coarse_graining as cg
from dem import params as dp
from tfm import params as tp

from .effects import Effect, Group, Registry, declared_params

BOTH = ("tfm", "dem")
DEM = ("dem",)
TFM = ("tfm",)


def _groups():
    return [
        Group("drag", "gas-particle drag law (one formula shared by TFM and CFD-DEM)", required_for=BOTH),
        Group("contact", "normal and tangential elastic contact law of the DEM", required_for=DEM),
        Group("friction", "tangential friction limit of the DEM contact"),
        Group("rolling", "rolling resistance torque"),
        Group("rotation", "integrate particle angular velocity"),
        Group("cohesion", "attractive particle-particle forces"),
        Group("coarse-graining", "DEM parcels standing for several particles each"),
        Group("gas-coupling", "form of the volume-averaged gas equations in CFD-DEM", required_for=DEM),
        Group("void-fraction", "particle-to-mesh void fraction in CFD-DEM", required_for=DEM),
        Group("lift", "shear lift on particles"),
        Group("magnus", "spin lift on particles"),
        Group("rotational-drag", "gas torque on spinning particles"),
        Group("granular-temperature", "granular energy balance of the TFM", required_for=TFM),
        Group("radial-distribution", "radial distribution function g0 of the TFM", required_for=TFM),
        Group("solids-pressure", "kinetic-collisional solids pressure of the TFM", required_for=TFM),
        Group("granular-viscosity", "kinetic-collisional shear viscosity of the TFM", required_for=TFM),
        Group("bulk-viscosity", "solids bulk viscosity of the TFM"),
        Group("frictional-viscosity", "frictional shear viscosity of the TFM in dense regions"),
        Group("frictional-pressure", "frictional pressure that holds the packing limit in the TFM"),
        Group("solids-wall", "solids boundary condition at walls in the TFM", required_for=TFM),
        Group("gas-turbulence", "turbulence model of the gas"),
    ]


def _drag():
    src = "seed 001 Eqs. 22-28; seed 002 Eqs. 1-5"
    return [
        Effect("drag-gidaspow", "drag", BOTH,
               "beta = phi Wen-Yu + (1 - phi) Ergun, phi = arctan(150*1.75 (0.2 - alpha_s))/pi + 0.5",
               src + " (Gidaspow 1994)", "Ergun in dense regions, Wen-Yu in dilute ones, arctan blend"),
        Effect("drag-ergun", "drag", BOTH,
               "beta = 150 alpha_s^2 mu/(alpha_g d^2) + 1.75 alpha_s rho_g |u_g - u_s|/d",
               "seed 001 Eq. 22 (Ergun 1952)", "packed-bed drag"),
        Effect("drag-wen-yu", "drag", BOTH,
               "beta = 3/4 C_D alpha_s alpha_g rho_g |u_g - u_s| alpha_g^-2.65 / d, "
               "C_D = 24/(alpha_g Re)(1 + 0.15 (alpha_g Re)^0.687) or 0.44",
               "seed 001 Eqs. 23-26 (Wen & Yu 1966)", "dilute drag"),
        Effect("drag-di-felice", "drag", BOTH,
               "F = 1/2 C_D rho_g pi d^2/4 alpha_g^2 |u_g - u_s|(u_g - u_s) alpha_g^-chi, "
               "chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)",
               "Di Felice, Int. J. Multiphase Flow 20 (1994) 153", "voidage function drag"),
        Effect("drag-beetstra", "drag", BOTH,
               "F/F_Stokes from lattice-Boltzmann fits of Beetstra, van der Hoef & Kuipers",
               "seed 003 ref. [10] (Beetstra et al., AIChE J. 53 (2007) 489)", "LBM-based drag (seed 003)"),
        Effect("drag-koch-hill", "drag", BOTH,
               "F/F_Stokes = F0(alpha_s) + F1(alpha_s) Re^2 or F2(alpha_s) + F3(alpha_s) Re (piecewise in Re)",
               "Hill, Koch & Ladd, J. Fluid Mech. 448 (2001) 243; Benyahia et al. 2006", "LBM-based drag"),
    ]


def _contact():
    return [
        Effect("contact-linear", "contact", DEM,
               "F = [K delta + gamma (u12.e12)] e12, gamma = -2 m12 ln(eta)/t_coll, "
               "t_coll = sqrt(pi^2 + ln^2 eta) sqrt(m12/K)",
               "seed 001 Eqs. 11-16", "linear spring-dashpot (Fluent DEM)", declared_params(dp.LinearSpringDashpot)),
        Effect("contact-hooke", "contact", DEM,
               "F = (k_n delta_n - gamma_n v_n) + (k_t delta_t - gamma_t v_t)",
               "seed 003 Eq. 5", "granular Hooke with given stiffnesses and damping constants",
               declared_params(dp.GranularHooke)),
        Effect("contact-hertz-mindlin", "contact", DEM,
               "F_n = -4/3 E* sqrt(R*) delta^3/2 - eta_n delta^1/4 v_n, F_t = -16/3 G* sqrt(R* delta) delta_t",
               "seed 002 Table 1 (Hertz 1882; Mindlin 1949; damping of Tsuji et al. 1992)",
               "Hertz normal, Mindlin tangential, damping from restitution", declared_params(dp.HertzMindlin)),
        Effect("friction-coulomb", "friction", DEM,
               "|F_t| <= mu |F_n|, tangential history spring truncated at the Coulomb limit",
               "seed 002 Table 2 (Cundall & Strack 1979)", "Coulomb friction with tangential history",
               declared_params(dp.CoulombFriction)),
        Effect("friction-dshf", "friction", DEM,
               "mu_f(v_r): stick-glide interpolation below v_glide, mu_glide up to v_limit, "
               "mu_glide (1 + v_ratio)/(1 + mu_ratio v_ratio) above",
               "seed 001 Eqs. 17-21", "velocity-dependent friction (Fluent 'friction-dshf')",
               declared_params(dp.FrictionDSHF)),
        Effect("rolling-friction", "rolling", DEM,
               "M_r = -mu_r |F_n| R* omega_rel/|omega_rel| (constant directional torque)",
               "seed 002 Table 2 (Zhou et al., Physica A 269 (1999) 536)", "rolling resistance",
               declared_params(dp.RollingFriction), requires=("particle-rotation",)),
        Effect("particle-rotation", "rotation", DEM,
               "I dw/dt = sum of contact and fluid torques", "seed 000 Eq. 2",
               "angular velocity of each particle is integrated"),
        Effect("cohesion-liquid-bridge", "cohesion", DEM,
               "F_cap(S) of a pendular bridge with rupture at S_c = (1 + theta/2) V^1/3",
               "Willett et al., Langmuir 16 (2000) 9396; Lian et al., J. Colloid Interface Sci. 161 "
               "(1993) 138; seed 003 (wet runs)", "liquid-bridge capillary cohesion of wet particles",
               declared_params(dp.LiquidBridge)),
        Effect(cg.CoarseGraining.effect, "coarse-graining", DEM,
               "parcel diameter s d for s^3 particles, N/s^3 parcels; K_linear, k_Hooke ~ s, gamma_Hooke ~ s^2, "
               "Hertz: same E at the parcel radius; drag per parcel s^3 F(d, Re_d); void fraction from the "
               "parcel volumes",
               "Bierwisch et al., J. Mech. Phys. Solids 57 (2009) 10 (contact scaling); Sakai & Koshizuka, "
               "Chem. Eng. Sci. 64 (2009) 533 (drag per parcel)",
               "coarse-grained DEM: fewer, larger parcels with the particles' restitution, stresses and drag",
               declared_params(cg.CoarseGraining)),
    ]


def _coupling():
    return [
        Effect("vans-model-a", "gas-coupling", DEM,
               "gas: -eps grad p + div(eps tau) - S_p; particles: -V_p grad p + drag",
               "seed 000 Eqs. 1, 3-4; seed 003 Eq. 2 (Zhou et al., J. Fluid Mech. 661 (2010) 482, set II)",
               "volume-averaged Navier-Stokes, pressure shared by both phases (model A)"),
        Effect("vans-model-b", "gas-coupling", DEM,
               "gas: -grad p + div(eps tau) - S_p/eps; particles: buoyancy + drag/eps",
               "Zhou et al., J. Fluid Mech. 661 (2010) 482, set I; seed 001 Eq. 5",
               "volume-averaged Navier-Stokes, pressure in the gas only (model B)"),
        Effect("void-fraction-centres", "void-fraction", DEM,
               "eps_c = 1 - sum_{p in c} V_p / V_c, clipped to [clip_min, 1]", "volume fraction from particle centres (CFD-DEM practice)",
               "each particle's volume counted in the cell holding its centre",
               declared_params(cp.VoidFractionParams, "clip_min")),
        Effect("void-fraction-smoothed", "void-fraction", DEM,
               "e - L^2 lap e = e_raw (Helmholtz filter), clipped to [clip_min, 1]",
               "as in the Lethe and CFDEM smoothing models",
               "centre-based void fraction smoothed over a length of a few particle diameters",
               declared_params(cp.VoidFractionParams, "filter_length", "clip_min")),
        Effect("lift-saffman", "lift", DEM,
               "F = 1.61 d^2 (mu rho_g)^1/2 |w_g|^-1/2 (u_g - u_p) x w_g, w_g = curl u_g",
               "seed 000 (Saffman, J. Fluid Mech. 22 (1965) 385; Mei 1992 correction)", "shear lift"),
        Effect("magnus", "magnus", DEM,
               "F = pi/8 d^3 rho_g (1/2 curl u_g - w_p) x (u_g - u_p)",
               "seed 000 (Rubinow & Keller, J. Fluid Mech. 11 (1961) 447)", "spin lift",
               requires=("particle-rotation",)),
        Effect("rotational-drag", "rotational-drag", DEM,
               "dw/dt = 15/(16 pi rho_p) C_w (1/2 curl u - w), C_w = 6.45/sqrt(Re_w) + 32.1/Re_w",
               "seed 001 Eqs. 6-8", "gas torque on spinning particles",
               requires=("particle-rotation",)),
    ]


def _tfm():
    return [
        Effect("granular-temperature-pde", "granular-temperature", TFM,
               "3/2 [d(alpha_s rho_s Theta)/dt + div(alpha_s rho_s Theta u_s)] = (-p_s I + tau_s):grad u_s "
               "+ div(k_Theta grad Theta) - gamma_Theta + phi, gamma_Theta = 12(1 - e^2) alpha_s^2 rho_s g0 "
               "Theta^3/2/(d sqrt(pi)), phi = -3 beta Theta",
               "seed 001 Eqs. 3-4", "transported granular temperature"),
        Effect("granular-temperature-algebraic", "granular-temperature", TFM,
               "production (-p_s I + tau_s):grad u_s = gamma_Theta + 3 beta Theta (local equilibrium)",
               "seed 001 Eq. 3 without transport, its Table 2's 'phase property' (Fluent's algebraic "
               "formulation; Syamlal et al., MFIX theory guide 1993)",
               "algebraic (equilibrium) granular temperature"),
        Effect("radial-distribution-lun", "radial-distribution", TFM,
               "g0 = [1 - (alpha_s/alpha_s,max)^1/3]^-1",
               "seed 001 Table 2 (Lun et al., J. Fluid Mech. 140 (1984) 223; Ogawa et al. 1980)",
               "radial distribution at contact"),
        Effect("solids-pressure-lun", "solids-pressure", TFM,
               "p_s = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0]",
               "seed 001 Table 2 (Lun et al., J. Fluid Mech. 140 (1984) 223)", "kinetic + collisional pressure"),
        Effect("viscosity-syamlal-obrien", "granular-viscosity", TFM,
               "mu_s = 4/5 alpha_s^2 rho_s d g0 (1+e) sqrt(Theta/pi) + alpha_s rho_s d sqrt(pi Theta)/(6(3-e)) "
               "[1 + 2/5 (1+e)(3e-1) alpha_s g0]",
               "seed 001 Table 2 (Syamlal, Rogers & O'Brien, MFIX theory guide 1993)", "shear viscosity"),
        Effect("viscosity-gidaspow", "granular-viscosity", TFM,
               "mu_s = 4/5 alpha_s^2 rho_s d g0 (1+e) sqrt(Theta/pi) + 10 rho_s d sqrt(pi Theta)/(96 (1+e) g0) "
               "[1 + 4/5 g0 alpha_s (1+e)]^2",
               "Gidaspow, Multiphase Flow and Fluidization (1994)", "shear viscosity"),
        Effect("bulk-viscosity-lun", "bulk-viscosity", TFM,
               "lambda_s = 4/3 alpha_s^2 rho_s d g0 (1+e) sqrt(Theta/pi)",
               "seed 001 Table 2 (Lun et al., J. Fluid Mech. 140 (1984) 223)", "bulk viscosity"),
        Effect("frictional-viscosity-schaeffer", "frictional-viscosity", TFM,
               "mu_fr = p_fr sin(phi) / (2 sqrt(I_2D)) for alpha_s > alpha_fr",
               "seed 001 Table 2 (Schaeffer, J. Differ. Equations 66 (1987) 19)", "frictional viscosity",
               declared_params(tp.FrictionalViscositySchaeffer)),
        Effect("frictional-viscosity-srivastava-sundaresan", "frictional-viscosity", TFM,
               "mu_fr = sqrt(2) p_fr sin(phi) / (2 sqrt(S:S + Theta/d^2)) for alpha_s > alpha_fr (critical state)",
               "Srivastava & Sundaresan, Powder Technol. 129 (2003) 72, Eq. 19",
               "frictional viscosity with the granular fluctuations",
               declared_params(tp.FrictionalViscositySrivastavaSundaresan)),
        Effect("frictional-pressure-ktgf", "frictional-pressure", TFM,
               "p_fr = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0] for alpha_s > alpha_fr (the kinetic-theory "
               "pressure, counted once in the momentum; the frictional viscosity scales with it)",
               "seed 001 Table 2 (Fluent's based-ktgf frictional pressure; Lun et al., J. Fluid Mech. 140 (1984) 223)",
               "frictional pressure from the kinetic theory", declared_params(tp.FrictionalPressureKTGF)),
        Effect("frictional-pressure", "frictional-pressure", TFM,
               "p_fr = Fr (alpha_s - alpha_fr)^n / max(alpha_max - alpha_s, gap_floor)^p for alpha_s > alpha_fr",
               "Johnson & Jackson, J. Fluid Mech. 176 (1987) 67; the gap floor of OpenFOAM's JohnsonJacksonSchaeffer "
               "(alphaDeltaMin)",
               "Johnson-Jackson frictional pressure with a finite gap floor",
               declared_params(tp.FrictionalPressureJohnsonJackson)),
        Effect("wall-johnson-jackson", "solids-wall", TFM,
               "tau_w = -pi/6 sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta) u_s,w/alpha_max; granular energy flux "
               "with wall restitution",
               "seed 001 section 3.5 (Johnson & Jackson, J. Fluid Mech. 176 (1987) 67)",
               "partial slip with specularity", declared_params(tp.WallJohnsonJackson)),
        Effect("turbulence-k-epsilon", "gas-turbulence", BOTH,
               "alpha_g rho_g Dk/Dt = div(alpha_g (mu_g + mu_t/sigma_k) grad k) + alpha_g (P_k - rho_g eps), "
               "eps likewise with C_1 eps/k P_k - C_2 rho_g eps^2/k; mu_t = rho_g C_mu k^2/eps in the gas stress; "
               "inlet k = 3/2 (I U)^2, eps = C_mu^3/4 k^3/2 / l",
               "Launder & Spalding, Comput. Methods Appl. Mech. Eng. 3 (1974) 269; seed 001 section 3.4.2 (k-epsilon "
               "dispersed, inlet intensity)",
               "standard k-epsilon gas of both models with the particle interaction sinks -2 beta k and "
               "-2 C_3eps beta eps (Elghobashi & Abou-Arab 1983); standard wall functions with "
               "walls.gas = 'wall-function' (docs/turbulence.md)",
               declared_params(cp.GasKEpsilon)),
        Effect("wall-johnson-jackson-li-benyahia", "solids-wall", TFM,
               "the Johnson-Jackson wall with phi' = phi_0 - 7 sqrt(6 pi) phi_0^2 r/(8 k) for r <= 4 k/(7 sqrt(6 pi) "
               "phi_0), 2 k/(7 sqrt(6 pi) r) above; r = |u_s,w|/sqrt(3 Theta), k = 7/2 mu_w (1 + e_w), phi_0(k) "
               "fitted",
               "Li & Benyahia, AIChE J. 58 (2012) 2058",
               "partial slip with the specularity of a flat frictional wall, falling as the slip ratio grows "
               "(Coulomb friction once every collision slides)", declared_params(tp.WallJohnsonJacksonLiBenyahia)),
        Effect("wall-solids-no-slip", "solids-wall", TFM, "u_s = 0 at walls", "standard", "solids stick"),
        Effect("wall-solids-free-slip", "solids-wall", TFM, "u_s.n = 0, tangential stress 0 at walls",
               "standard", "solids slide freely"),
    ]


def build_registry() -> Registry:
    reg = Registry()
    for g in _groups():
        reg.add_group(g)
    for e in _drag() + _contact() + _coupling() + _tfm():
        reg.add(e)
    return reg


REGISTRY = build_registry()
