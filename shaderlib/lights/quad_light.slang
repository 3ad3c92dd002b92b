// Quad (polygonal area) lights, added to the library by this one file alone: no other module names them.
// The light extends IBxDF with a requirement (IAcceptQuadLight), so generic code bounded by IBxDF can hand
// any BxDF a quad light, and supplies that requirement for each BxDF in its own extension, evaluated in
// closed form:
// - Lambertian: the exact cosine integral of the polygon (Lambert's edge formula), after clipping the
//   polygon to the upper hemisphere of the normal, so quads crossing the horizon stay exact.
// - GGX (and the specular lobe of the metallic-roughness mix): linearly transformed cosines (Heitz, Dupuy,
//   Hill and Neubelt 2016). The polygon is transformed by M^-1(roughness, view angle), clipped and
//   integrated with the same edge formula; the result is scaled by the fitted magnitude and Fresnel terms.
//   The matrices come from shaderlib/tools/fit_ltc.cpp, pasted between the GENERATED markers below
//   (docs/quad-light.md gives the fitting method and its error).
module quad_light;

import bxdf;
import lights;

struct QuadLight;

// A BxDF that can integrate itself over a quad light (the quad light's requirement on every BxDF).
interface IAcceptQuadLight {
    // Outgoing radiance towards wo from the light's whole area: the integral of f * cos * radiance.
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo);
};

// Every BxDF must now accept quad lights; generic code bounded by IBxDF may call acceptQuadLight.
extension IBxDF : IAcceptQuadLight {}

// A one-sided quad emitting uniform radiance color * intensity (nits) towards
// cross(corners[1] - corners[0], corners[3] - corners[0]); the corners go round the quad in order.
struct QuadLight : ILightEnv {
    float3 corners[4];
    float3 color;
    float intensity;

    // The light's contribution to the BxDF at geom: the BxDF integrates itself over the quad.
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return bxdf.acceptQuadLight(this, geom, wo);
    }
};

// ---------------------------------------------------------------------------------------------------------
// Polygon integration

// Lambert's edge term for the arc from a to b: the angle between them times the unit normal of their plane
// (its z component is the edge's share of the cosine integral; the whole vector sums to the polygon's vector
// form factor). atan2 of |a x b| and a . b keeps the angle accurate near 0 and pi, where acos loses it; a and
// b are normalized so the degenerate-edge threshold is scale free.
float3 quadEdgeIntegral(float3 a, float3 b) {
    float3 ua = normalize(a);
    float3 ub = normalize(b);
    float3 c = cross(ua, ub);
    float s = length(c);
    if (s < 1e-7) return float3(0, 0, 0);  // a repeated vertex (clipping makes them): no arc, no contribution
    return c * (atan2(s, dot(ua, ub)) / s);
}

// The vector form factor of the quad v (vertices relative to the shading point, z along the normal) clipped
// to z >= 0: its z is the integral of max(cos theta, 0) / pi over the quad, in [0, 1], positive when the
// emitting side faces the point; its direction is the mean incident direction. Clipping is Sutherland-Hodgman
// (at most 8 vertices, even for a non-convex quad), then Lambert's formula sums the edges.
float3 quadClippedVectorIntegral(float3 v[4]) {
    float3 clipped[8];
    int count = 0;
    for (int i = 0; i < 4; i++) {
        float3 a = v[i];
        float3 b = v[(i + 1) & 3];
        if (a.z >= 0.0) {
            clipped[count] = a;
            count++;
        }
        if ((a.z >= 0.0) != (b.z >= 0.0)) {
            clipped[count] = lerp(a, b, a.z / (a.z - b.z));
            count++;
        }
    }
    float3 sum = float3(0, 0, 0);
    for (int j = 0; j < count; j++) {
        int next = j + 1 < count ? j + 1 : 0;
        sum += quadEdgeIntegral(clipped[next], clipped[j]);  // reversed: the emitting side counts positive
    }
    return sum / (2.0 * kPi);
}

// Whether the shading point is on the emitting side of the quad's plane.
bool quadFacesPoint(float3 corners[4], float3 position) {
    float3 lightNormal = cross(corners[1] - corners[0], corners[3] - corners[0]);
    return dot(position - corners[0], lightNormal) > 0.0;
}

// A right-handed frame (t1, t2, n) around the normal, t1 towards wo's tangential part (the LTC tables are
// fitted with the view direction in the x-z plane); any tangent when wo is along n (or zero).
float3x3 quadShadingFrame(float3 n, float3 wo) {
    float3 t = wo - n * dot(n, wo);
    if (dot(t, t) < 1e-10) t = abs(n.x) < 0.9 ? cross(n, float3(1, 0, 0)) : cross(n, float3(0, 1, 0));
    float3 t1 = normalize(t);
    float3 t2 = cross(n, t1);
    return float3x3(t1, t2, n);  // rows: mul(frame, d) gives d's coordinates in the frame
}

// The quad's corners relative to the shading point, in the frame.
void quadLocalCorners(float3 corners[4], float3 position, float3x3 frame, out float3 local[4]) {
    for (int i = 0; i < 4; i++) local[i] = mul(frame, corners[i] - position);
}

// The quad's vector form factor at geom in world space (see quadClippedVectorIntegral); zero from behind.
// dot(result, n) is the exact integral of max(cos, 0) / pi over the quad; its direction the mean incidence.
float3 quadVectorFormFactor(float3 corners[4], SurfaceGeometry geom) {
    if (!quadFacesPoint(corners, geom.position)) return float3(0, 0, 0);
    float3x3 frame = quadShadingFrame(geom.normal, float3(0, 0, 0));
    float3 local[4];
    quadLocalCorners(corners, geom.position, frame, local);
    float3 f = quadClippedVectorIntegral(local);
    if (f.z <= 0.0) return float3(0, 0, 0);
    return mul(f, frame);  // back to world space: f.x * t1 + f.y * t2 + f.z * n
}

// The exact integral of max(cos theta, 0) / pi over the quad at geom, in [0, 1] (the form factor):
// a Lambertian surface of albedo rho lit by radiance L from the quad reflects rho * L * this.
float quadFormFactor(float3 corners[4], SurfaceGeometry geom) {
    return max(dot(quadVectorFormFactor(corners, geom), geom.normal), 0.0);
}

// ---------------------------------------------------------------------------------------------------------
// LTC tables: kLtcInverse[r * kLtcSize + c] holds M^-1 of the GGX lobe (with Smith height-correlated masking,
// f0 = 1) at perceptual roughness kLtcMinRoughness + (1 - kLtcMinRoughness) * r / (kLtcSize - 1) and view
// cosine max(1 - (c / (kLtcSize - 1))^2, kLtcMinCosine), in the frame (t1, t2, n) with the view in the x-z plane, as
// (m00, m02, m20, m22) normalized by m11 (the edge formula is scale invariant):
// M^-1 = [[m00, 0, m02], [0, 1, 0], [m20, 0, m22]]. kLtcMagnitude holds (A, B, 0, 0): the lobe's directional
// albedo with Schlick's Fresnel is f0 * A + B.

// BEGIN GENERATED LTC TABLE (shaderlib/tools/fit_ltc.cpp; regenerate with facet-fit-ltc --write)
static const int kLtcSize = 16;
static const float kLtcMinRoughness = 0.04472136;
static const float kLtcMinCosine = 0.02;
static const float4 kLtcInverse[256] = {
    // roughness 0.04472136
    float4(0.9999999, -1.994032e-10, 1.914811e-07, 0.003999984), float4(0.9911309, 0.09375753, -0.0003741919, 0.003964587),
    float4(0.964761, 0.1843847, -0.0007322624, 0.003860035), float4(0.9216018, 0.2688004, -0.001058523, 0.003691251),
    float4(0.8628386, 0.3440233, -0.00133902, 0.003466106), float4(0.7901308, 0.4072236, -0.001561978, 0.003194967),
    float4(0.7056117, 0.4557792, -0.00171832, 0.002890071), float4(0.6118878, 0.4873355, -0.001801937, 0.002564851),
    float4(0.5120361, 0.4998692, -0.001840265, 0.002203457), float4(0.4095665, 0.4917167, -0.001832463, 0.001799828),
    float4(0.3086499, 0.46194, -0.0017174, 0.001429423), float4(0.2136779, 0.4099298, -0.001488541, 0.001144383),
    float4(0.1296327, 0.3359378, -0.001283645, 0.0006736162), float4(0.06197184, 0.2411418, -0.0008227084, 0.0007985032),
    float4(0.01662862, 0.1279067, -0.0004760699, 0.0003370064), float4(0.0004167973, 0.02061263, -7.915408e-05, 2.238627e-05),
    // roughness 0.1084066
    float4(0.9999214, -1.48668e-06, 0.000244514, 0.02350096), float4(0.9910551, 0.09374872, -0.00195468, 0.0233161),
    float4(0.964695, 0.1843695, -0.004064401, 0.02272435), float4(0.9215558, 0.2687818, -0.005995384, 0.02175273),
    float4(0.8628261, 0.3440081, -0.007666928, 0.02044488), float4(0.7901678, 0.407224, -0.009010142, 0.01885863),
    float4(0.7057146, 0.4558141, -0.009970305, 0.01706297), float4(0.6120711, 0.4874312, -0.010509, 0.01513432),
    float4(0.5123131, 0.5000629, -0.01060556, 0.0131519), float4(0.4099876, 0.4921085, -0.01025269, 0.01119777),
    float4(0.3091143, 0.4624701, -0.009460921, 0.009348832), float4(0.2141918, 0.4106756, -0.008246338, 0.007689779),
    float4(0.1304379, 0.3376476, -0.00632815, 0.00711306), float4(0.06265075, 0.2431858, -0.004617308, 0.005547114),
    float4(0.01731872, 0.13185, -0.002010559, 0.008149131), float4(0.0009828949, 0.03153408, -0.0002250777, 0.01339818),
    // roughness 0.1720918
    float4(0.9981785, -0.0001216099, 0.008109821, 0.05919749), float4(0.9892699, 0.09345033, 0.003054707, 0.05948764),
    float4(0.9630153, 0.1839116, -0.002347513, 0.05875224), float4(0.9200525, 0.268192, -0.007545293, 0.05700364),
    float4(0.8615791, 0.343333, -0.01231547, 0.05429935), float4(0.7892939, 0.406552, -0.01644604, 0.05074149),
    float4(0.7073162, 0.4565123, -0.01770104, 0.04779595), float4(0.6138252, 0.4883961, -0.02037139, 0.04302101),
    float4(0.5142382, 0.5013752, -0.02199992, 0.03778995), float4(0.412715, 0.4945804, -0.02132105, 0.03368881),
    float4(0.3118191, 0.4654636, -0.02123361, 0.02755124), float4(0.2167677, 0.4141497, -0.01915652, 0.02261244),
    float4(0.1331734, 0.3422394, -0.01290249, 0.02598769), float4(0.06572697, 0.2506017, -0.007231474, 0.03134213),
    float4(0.02050464, 0.1462115, -0.004508454, 0.02530241), float4(0.004839057, 0.06958788, -0.0007594742, 0.03864241),
    // roughness 0.2357771
    float4(1.000961, -6.774748e-05, 0.00235579, 0.1112352), float4(0.9920187, 0.09378901, -0.008758757, 0.1104025),
    float4(0.965521, 0.1844611, -0.01897262, 0.1075923), float4(0.922302, 0.2688627, -0.02767519, 0.1031334),
    float4(0.8637085, 0.3440792, -0.03462725, 0.0973965), float4(0.7918424, 0.4075084, -0.03807524, 0.09159661),
    float4(0.7089958, 0.4567661, -0.03572795, 0.08817122), float4(0.6173319, 0.4896518, -0.03173532, 0.08601465),
    float4(0.5182981, 0.5034988, -0.03808537, 0.07423898), float4(0.4182349, 0.4983696, -0.0335476, 0.07128176),
    float4(0.3191186, 0.4720758, -0.02816731, 0.0696004), float4(0.2248819, 0.4240586, -0.02850781, 0.05723211),
    float4(0.1425953, 0.3574005, -0.01862941, 0.06367389), float4(0.07515583, 0.2722793, -0.01487688, 0.05512734),
    float4(0.02948661, 0.1712614, -0.004998871, 0.07459139), float4(0.01522082, 0.1120133, -0.001549072, 0.07582391),
    // roughness 0.2994623
    float4(0.9985959, -0.0002416271, 0.005362673, 0.1793525), float4(0.9897849, 0.09324965, -0.008956921, 0.1785272),
    float4(0.9641399, 0.1835639, -0.02000144, 0.1754358), float4(0.9223851, 0.2677616, -0.02728512, 0.1711762),
    float4(0.8655455, 0.3429968, -0.03137822, 0.1665898), float4(0.7956202, 0.4068301, -0.03372587, 0.1617198),
    float4(0.7149785, 0.4571951, -0.03569089, 0.15607), float4(0.6250557, 0.4919564, -0.04478309, 0.1438474),
    float4(0.5281351, 0.5075586, -0.04581327, 0.1350882), float4(0.4303893, 0.5056278, -0.04549151, 0.1256042),
    float4(0.3340434, 0.484042, -0.04023126, 0.1205339), float4(0.2446616, 0.4451432, -0.03075688, 0.1221916),
    float4(0.1629379, 0.3863676, -0.0307067, 0.1037681), float4(0.0957266, 0.3066197, -0.01916062, 0.1113579),
    float4(0.05100099, 0.2220305, -0.010171, 0.1154026), float4(0.0417805, 0.1837749, -0.002729481, 0.1308383),
    // roughness 0.3631476
    float4(1.000686, 0.0004631579, -0.006727901, 0.2635842), float4(0.9912679, 0.09233736, -0.005091001, 0.2630344),
    float4(0.9659368, 0.1818039, -0.0125855, 0.2611235), float4(0.9266328, 0.2663368, -0.02632034, 0.2557632),
    float4(0.8727201, 0.3425751, -0.03885376, 0.2479005), float4(0.8052655, 0.4069281, -0.04061308, 0.2420897),
    float4(0.7294149, 0.4591581, -0.03714317, 0.2394602), float4(0.6415113, 0.4967571, -0.05850202, 0.2180278),
    float4(0.5494865, 0.516896, -0.05978874, 0.2068564), float4(0.4566428, 0.520238, -0.0536232, 0.2016438),
    float4(0.3652302, 0.5063145, -0.04725847, 0.1963673), float4(0.2790462, 0.4749894, -0.03879948, 0.1941131),
    float4(0.199327, 0.423428, -0.03463363, 0.1834788), float4(0.1355925, 0.3579048, -0.0235033, 0.1868326),
    float4(0.09278622, 0.288443, -0.01521185, 0.18361), float4(0.09428183, 0.2667552, -0.004280717, 0.2123688),
    // roughness 0.4268328
    float4(1.001006, 0.0003488071, -0.003547113, 0.3622886), float4(0.9909912, 0.09072675, -0.00605346, 0.361601),
    float4(0.9668473, 0.1797216, -0.02442584, 0.3569046), float4(0.9295766, 0.2628699, -0.03465174, 0.3507163),
    float4(0.8799133, 0.3383813, -0.0409255, 0.3442799), float4(0.8162233, 0.4018755, -0.03525967, 0.3431686),
    float4(0.7439607, 0.457409, -0.0588531, 0.3242547), float4(0.6651847, 0.4985098, -0.06537791, 0.3117499),
    float4(0.5794561, 0.5230673, -0.06835082, 0.2978333), float4(0.4947093, 0.5334425, -0.0615985, 0.2924547),
    float4(0.4107577, 0.5279447, -0.0544282, 0.2874934), float4(0.3311569, 0.506267, -0.04645609, 0.2832928),
    float4(0.2574039, 0.4678016, -0.04542441, 0.2673314), float4(0.201037, 0.4160945, -0.02473809, 0.2898213),
    float4(0.1679134, 0.3682965, -0.02154537, 0.2828211), float4(0.196627, 0.368904, -0.007422157, 0.345272),
    // roughness 0.4905181
    float4(0.9992212, -0.000112953, 0.00102495, 0.471951), float4(0.9933664, 0.08845897, -0.009836655, 0.4710477),
    float4(0.9716574, 0.1744125, -0.0202069, 0.468079), float4(0.9385526, 0.2561838, -0.03256343, 0.4618935),
    float4(0.8902559, 0.3288051, -0.03506784, 0.4571133), float4(0.8323052, 0.3942856, -0.05032568, 0.4450617),
    float4(0.7660081, 0.4497659, -0.06869756, 0.4263012), float4(0.6933479, 0.4915184, -0.07404495, 0.4114144),
    float4(0.6186077, 0.5179843, -0.0574639, 0.4149853), float4(0.5407613, 0.5335417, -0.0631966, 0.3977486),
    float4(0.4682304, 0.5377776, -0.06086016, 0.3885745), float4(0.399216, 0.5269119, -0.05369915, 0.3863407),
    float4(0.3354214, 0.5024223, -0.05743491, 0.3665581), float4(0.2876514, 0.4667831, -0.0482508, 0.3678925),
    float4(0.2700061, 0.4348317, -0.0367855, 0.3875967), float4(0.3096895, 0.4281787, -0.009579913, 0.475235),
    // roughness 0.5542033
    float4(0.9997796, -5.531557e-05, 0.0004591501, 0.5880764), float4(0.9939367, 0.08316965, -0.006044966, 0.5875261),
    float4(0.9761848, 0.1637282, -0.008894326, 0.585691), float4(0.9445161, 0.242417, -0.02935176, 0.5785044),
    float4(0.9060523, 0.3148854, -0.04318867, 0.5689667), float4(0.8574909, 0.377166, -0.04287083, 0.56441),
    float4(0.7990565, 0.434445, -0.07240275, 0.5411261), float4(0.7348312, 0.4722702, -0.0550535, 0.5422614),
    float4(0.6691665, 0.5066209, -0.07297639, 0.5177054), float4(0.6011306, 0.524893, -0.07334494, 0.5039623),
    float4(0.5372286, 0.5304913, -0.06356855, 0.5011256), float4(0.4769851, 0.5247524, -0.05854422, 0.4938684),
    float4(0.429415, 0.5129831, -0.05404772, 0.4937687), float4(0.3945288, 0.4910947, -0.04833581, 0.4980113),
    float4(0.3822093, 0.461259, -0.03242808, 0.5287727), float4(0.4166965, 0.4476286, -0.01341714, 0.5950669),
    // roughness 0.6178885
    float4(1.000451, 9.64481e-05, -0.0004192148, 0.7034853), float4(0.9946703, 0.07629969, -0.00810101, 0.7022079),
    float4(0.9794534, 0.1515898, -0.02059691, 0.6982712), float4(0.9530531, 0.2224161, -0.03018291, 0.692002),
    float4(0.9205255, 0.2876747, -0.03473994, 0.6859381), float4(0.8774541, 0.3450357, -0.0382478, 0.6785606),
    float4(0.8311561, 0.3996401, -0.06057296, 0.6610944), float4(0.7811644, 0.4389469, -0.04915957, 0.660273),
    float4(0.7259514, 0.4689842, -0.04685949, 0.6532031), float4(0.6706151, 0.4940176, -0.06379511, 0.6310023),
    float4(0.6170054, 0.5060478, -0.06808777, 0.6160754), float4(0.5672274, 0.503928, -0.05679632, 0.6174232),
    float4(0.525976, 0.4937549, -0.04942594, 0.6170125), float4(0.5007641, 0.4817592, -0.05017941, 0.6222027),
    float4(0.4966964, 0.4538623, -0.01702027, 0.6737435), float4(0.5183013, 0.4380554, -0.01537449, 0.7188955),
    // roughness 0.6815738
    float4(1.000077, -9.174716e-05, 0.0005101473, 0.811128), float4(0.9959537, 0.06547732, -0.003074443, 0.8104915),
    float4(0.9839475, 0.1316698, -0.01635208, 0.8069269), float4(0.9639331, 0.1935498, -0.02333838, 0.8022755),
    float4(0.9384161, 0.2503369, -0.02455909, 0.7977355), float4(0.9060099, 0.3045719, -0.03917851, 0.7879616),
    float4(0.8684468, 0.352085, -0.05187028, 0.7754748), float4(0.825157, 0.388726, -0.05256318, 0.7673914),
    float4(0.7822271, 0.4228503, -0.07006067, 0.7482903), float4(0.7418912, 0.444577, -0.06450161, 0.7444156),
    float4(0.6966284, 0.4543784, -0.0576706, 0.7404926), float4(0.6575229, 0.4601104, -0.06176874, 0.7284752),
    float4(0.6256662, 0.4550527, -0.05255939, 0.7341105), float4(0.6069186, 0.4433068, -0.03888643, 0.7526437),
    float4(0.6059332, 0.418836, -0.001938409, 0.8087045), float4(0.6122813, 0.4060073, -0.0192235, 0.845429),
    // roughness 0.745259
    float4(1.000109, 7.094672e-05, -0.0002212516, 0.9066507), float4(0.9971886, 0.05362534, -0.004056719, 0.9059515),
    float4(0.9880973, 0.1070482, -0.01196179, 0.9035188), float4(0.9736445, 0.1557709, -0.009087011, 0.9011457),
    float4(0.9538593, 0.2065165, -0.02750594, 0.8934287), float4(0.929084, 0.2500834, -0.03329045, 0.8862596),
    float4(0.9016397, 0.2844304, -0.02018267, 0.8857487), float4(0.8717926, 0.3225211, -0.04295956, 0.8701769),
    float4(0.8379836, 0.3454805, -0.03244437, 0.8687244), float4(0.8041892, 0.3718536, -0.057438, 0.84865),
    float4(0.7754203, 0.3776103, -0.02447008, 0.8647573), float4(0.7442882, 0.3902533, -0.04604553, 0.8499101),
    float4(0.7184262, 0.3882085, -0.03733523, 0.8575253), float4(0.7012194, 0.3806654, -0.02864399, 0.8741033),
    float4(0.6978512, 0.3731576, -0.03189438, 0.9083003), float4(0.6999888, 0.3526672, -0.01529185, 0.9833718),
    // roughness 0.8089443
    float4(1.000109, -1.23179e-08, 7.083516e-05, 0.9873234), float4(0.9981037, 0.03978294, -0.002446395, 0.9868398),
    float4(0.9919683, 0.08036738, -0.0108459, 0.9849082), float4(0.9825391, 0.1182876, -0.01414735, 0.9822527),
    float4(0.9692112, 0.1551164, -0.02117342, 0.9782729), float4(0.9527274, 0.1882144, -0.02389058, 0.9746324),
    float4(0.9326771, 0.2174801, -0.02503099, 0.9700607), float4(0.9120902, 0.2478733, -0.04204852, 0.9604151),
    float4(0.8906306, 0.2675884, -0.03474712, 0.9592906), float4(0.8652964, 0.2814488, -0.02512224, 0.959889),
    float4(0.8429976, 0.2977658, -0.03750567, 0.9516409), float4(0.8234833, 0.2993567, -0.01430502, 0.9660758),
    float4(0.8035078, 0.3062152, -0.02763879, 0.9661311), float4(0.7882314, 0.3063316, -0.03266808, 0.9843637),
    float4(0.7875596, 0.2979777, -0.01941004, 1.039803), float4(0.7928822, 0.2738048, 0.01841911, 1.142651),
    // roughness 0.8726295
    float4(1.000088, 6.914569e-09, 7.453484e-05, 1.052565), float4(0.9988113, 0.02588323, -0.002078449, 1.052244),
    float4(0.9953985, 0.05236968, -0.007803911, 1.051143), float4(0.9892075, 0.07569001, -0.004853704, 1.050456),
    float4(0.9818573, 0.09979881, -0.008551357, 1.049043), float4(0.9716714, 0.1220119, -0.01092569, 1.04747),
    float4(0.960339, 0.1423424, -0.01279392, 1.045407), float4(0.9462554, 0.159318, -0.01085372, 1.044338),
    float4(0.9329505, 0.17881, -0.02419628, 1.041437), float4(0.9195881, 0.1926372, -0.02662083, 1.043201),
    float4(0.9040251, 0.2007027, -0.02006116, 1.048773), float4(0.8891702, 0.2102486, -0.02776528, 1.051228),
    float4(0.8771543, 0.2124229, -0.02066105, 1.071724), float4(0.8669646, 0.2128282, -0.01868477, 1.09987),
    float4(0.8681246, 0.2101296, -0.01286189, 1.16696), float4(0.8684189, 0.1891876, 0.02227174, 1.288729),
    // roughness 0.9363148
    float4(1.000143, -7.430026e-05, 0.0003399041, 1.103198), float4(0.9995296, 0.01254822, -0.001695504, 1.103186),
    float4(0.9980715, 0.02486975, -0.003151792, 1.103358), float4(0.9955298, 0.03656045, -0.00336203, 1.104209),
    float4(0.9922526, 0.04791769, -0.003867228, 1.104804), float4(0.9877581, 0.06021353, -0.009530818, 1.105759),
    float4(0.9832475, 0.07030675, -0.009653377, 1.107929), float4(0.9772363, 0.08041325, -0.01273863, 1.110929),
    float4(0.969962, 0.08606904, -0.004586899, 1.115544), float4(0.9633795, 0.0958591, -0.0128698, 1.120536),
    float4(0.9567226, 0.1022289, -0.01372954, 1.131146), float4(0.9498488, 0.1060017, -0.01074527, 1.147212),
    float4(0.9436184, 0.1063902, -0.00190405, 1.173159), float4(0.9381506, 0.1090351, -0.004897265, 1.213135),
    float4(0.9393049, 0.1111914, -0.008859669, 1.292946), float4(0.936392, 0.09260332, 0.02511433, 1.441769),
    // roughness 1.0
    float4(1.000259, 1.413727e-05, 5.949169e-05, 1.140793), float4(0.9998876, 0.0002110438, -0.0006135387, 1.141013),
    float4(1.0, 3.708216e-05, -3.260007e-05, 1.14222), float4(0.9998181, 7.546898e-05, -0.0001576715, 1.144823),
    float4(0.999942, 3.594183e-05, -5.094939e-05, 1.147979), float4(1.000116, 0.0001707266, -0.0005482994, 1.152873),
    float4(0.9991924, 0.0001014346, -0.0004396904, 1.15848), float4(1.000222, 6.101205e-05, -0.0002969069, 1.166769),
    float4(1.001096, -4.306712e-05, 0.0001705961, 1.178171), float4(0.9999618, -0.0007339781, 0.002348002, 1.191118),
    float4(1.000352, -0.0002925873, 0.0008889094, 1.208461), float4(1.000768, -0.0005453137, 0.001912458, 1.23415),
    float4(1.000304, -6.292784e-05, 0.0005330621, 1.266292), float4(1.000574, 0.000435801, -0.0008953797, 1.322608),
    float4(1.002467, -0.002239642, 0.006340936, 1.419345), float4(0.9973346, -0.01436989, 0.02744471, 1.602666),
};
static const float4 kLtcMagnitude[256] = {
    // roughness 0.04472136
    float4(1.0, 4.666287e-11, 0.0, 0.0), float4(1.000001, 1.508558e-11, 0.0, 0.0),
    float4(1.000002, 1.981272e-09, 0.0, 0.0), float4(1.000003, 1.046915e-07, 0.0, 0.0),
    float4(1.000002, 1.834646e-06, 0.0, 0.0), float4(0.9999875, 1.701526e-05, 0.0, 0.0),
    float4(0.9999003, 0.0001051576, 0.0, 0.0), float4(0.9995158, 0.0004907607, 0.0, 0.0),
    float4(0.9981433, 0.001864321, 0.0, 0.0), float4(0.9939573, 0.006051537, 0.0, 0.0),
    float4(0.9826597, 0.01735041, 0.0, 0.0), float4(0.9550197, 0.04499171, 0.0, 0.0),
    float4(0.8926155, 0.1073684, 0.0, 0.0), float4(0.7609867, 0.2390096, 0.0, 0.0),
    float4(0.4986938, 0.5012208, 0.0, 0.0), float4(0.09945339, 0.8949494, 0.0, 0.0),
    // roughness 0.1084066
    float4(0.9998767, 1.544984e-07, 0.0, 0.0), float4(0.9998763, 1.761164e-07, 0.0, 0.0),
    float4(0.9998745, 2.798436e-07, 0.0, 0.0), float4(0.9998709, 6.881242e-07, 0.0, 0.0),
    float4(0.9998633, 3.332001e-06, 0.0, 0.0), float4(0.999838, 2.117945e-05, 0.0, 0.0),
    float4(0.9997018, 0.0001154907, 0.0, 0.0), float4(0.9992386, 0.0005144084, 0.0, 0.0),
    float4(0.9979786, 0.001916033, 0.0, 0.0), float4(0.9937169, 0.00615299, 0.0, 0.0),
    float4(0.9823374, 0.01752089, 0.0, 0.0), float4(0.9545621, 0.04517895, 0.0, 0.0),
    float4(0.8921874, 0.1072958, 0.0, 0.0), float4(0.761382, 0.2374939, 0.0, 0.0),
    float4(0.5036049, 0.4917387, 0.0, 0.0), float4(0.1522684, 0.7522366, 0.0, 0.0),
    // roughness 0.1720918
    float4(0.9990814, 7.261386e-07, 0.0, 0.0), float4(0.9990378, 7.738351e-07, 0.0, 0.0),
    float4(0.9990271, 1.470984e-06, 0.0, 0.0), float4(0.9990243, 3.352601e-06, 0.0, 0.0),
    float4(0.9990014, 8.678183e-06, 0.0, 0.0), float4(0.998998, 3.5466e-05, 0.0, 0.0),
    float4(0.9987232, 0.0001514697, 0.0, 0.0), float4(0.9981141, 0.0006017605, 0.0, 0.0),
    float4(0.9965792, 0.002108547, 0.0, 0.0), float4(0.9918634, 0.00650493, 0.0, 0.0),
    float4(0.9798624, 0.01803538, 0.0, 0.0), float4(0.9514207, 0.04558599, 0.0, 0.0),
    float4(0.8889657, 0.1063341, 0.0, 0.0), float4(0.761641, 0.2300587, 0.0, 0.0),
    float4(0.5183896, 0.4511395, 0.0, 0.0), float4(0.2849561, 0.6209402, 0.0, 0.0),
    // roughness 0.2357771
    float4(0.9966228, 2.375286e-06, 0.0, 0.0), float4(0.9965877, 2.828932e-06, 0.0, 0.0),
    float4(0.9965708, 4.927907e-06, 0.0, 0.0), float4(0.9965961, 1.006016e-05, 0.0, 0.0),
    float4(0.9964157, 2.498325e-05, 0.0, 0.0), float4(0.9960994, 7.192854e-05, 0.0, 0.0),
    float4(0.995688, 0.0002396045, 0.0, 0.0), float4(0.9947203, 0.0007952891, 0.0, 0.0),
    float4(0.992367, 0.002491761, 0.0, 0.0), float4(0.9867228, 0.007153841, 0.0, 0.0),
    float4(0.9732855, 0.01884378, 0.0, 0.0), float4(0.9436068, 0.04574855, 0.0, 0.0),
    float4(0.8810575, 0.1025624, 0.0, 0.0), float4(0.7572763, 0.2109542, 0.0, 0.0),
    float4(0.5479316, 0.3758542, 0.0, 0.0), float4(0.4323065, 0.5058464, 0.0, 0.0),
    // roughness 0.2994623
    float4(0.9907311, 5.636283e-06, 0.0, 0.0), float4(0.9906695, 6.813148e-06, 0.0, 0.0),
    float4(0.9904873, 1.124153e-05, 0.0, 0.0), float4(0.9902514, 2.281929e-05, 0.0, 0.0),
    float4(0.989859, 5.289712e-05, 0.0, 0.0), float4(0.9890529, 0.0001350221, 0.0, 0.0),
    float4(0.988123, 0.0003803988, 0.0, 0.0), float4(0.9862282, 0.001085934, 0.0, 0.0),
    float4(0.9826433, 0.003016091, 0.0, 0.0), float4(0.9751621, 0.007929104, 0.0, 0.0),
    float4(0.9597119, 0.01945967, 0.0, 0.0), float4(0.9273969, 0.04447505, 0.0, 0.0),
    float4(0.8645277, 0.0939102, 0.0, 0.0), float4(0.7514479, 0.1795621, 0.0, 0.0),
    float4(0.5920198, 0.2950858, 0.0, 0.0), float4(0.5582835, 0.400196, 0.0, 0.0),
    // roughness 0.3631476
    float4(0.9787483, 1.083541e-05, 0.0, 0.0), float4(0.9786472, 1.318415e-05, 0.0, 0.0),
    float4(0.978285, 2.178809e-05, 0.0, 0.0), float4(0.9777166, 4.328264e-05, 0.0, 0.0),
    float4(0.9767659, 9.501588e-05, 0.0, 0.0), float4(0.9752977, 0.0002252321, 0.0, 0.0),
    float4(0.9732701, 0.0005618979, 0.0, 0.0), float4(0.969832, 0.001420057, 0.0, 0.0),
    float4(0.9640842, 0.003542544, 0.0, 0.0), float4(0.9539772, 0.008489316, 0.0, 0.0),
    float4(0.9353489, 0.0192626, 0.0, 0.0), float4(0.9007371, 0.04096479, 0.0, 0.0),
    float4(0.8418129, 0.08062454, 0.0, 0.0), float4(0.7499685, 0.143755, 0.0, 0.0),
    float4(0.6496753, 0.2268379, 0.0, 0.0), float4(0.6569546, 0.3117482, 0.0, 0.0),
    // roughness 0.4268328
    float4(0.9571846, 1.787852e-05, 0.0, 0.0), float4(0.95698, 2.167815e-05, 0.0, 0.0),
    float4(0.956332, 3.553267e-05, 0.0, 0.0), float4(0.9552107, 6.874376e-05, 0.0, 0.0),
    float4(0.9534621, 0.0001453929, 0.0, 0.0), float4(0.9508672, 0.0003229479, 0.0, 0.0),
    float4(0.947361, 0.0007418717, 0.0, 0.0), float4(0.9419101, 0.001710234, 0.0, 0.0),
    float4(0.9337773, 0.003884791, 0.0, 0.0), float4(0.9208327, 0.008544569, 0.0, 0.0),
    float4(0.9002197, 0.01793408, 0.0, 0.0), float4(0.8667998, 0.0354973, 0.0, 0.0),
    float4(0.8172746, 0.06548356, 0.0, 0.0), float4(0.7537012, 0.1111058, 0.0, 0.0),
    float4(0.7018922, 0.1731407, 0.0, 0.0), float4(0.731025, 0.2416127, 0.0, 0.0),
    // roughness 0.4905181
    float4(0.9223096, 2.610968e-05, 0.0, 0.0), float4(0.9219706, 3.145472e-05, 0.0, 0.0),
    float4(0.9209565, 5.073225e-05, 0.0, 0.0), float4(0.9192203, 9.571402e-05, 0.0, 0.0),
    float4(0.9165721, 0.0001943853, 0.0, 0.0), float4(0.9128629, 0.000409365, 0.0, 0.0),
    float4(0.9077901, 0.0008760645, 0.0, 0.0), float4(0.9006921, 0.001870131, 0.0, 0.0),
    float4(0.890794, 0.003928266, 0.0, 0.0), float4(0.8767744, 0.00801165, 0.0, 0.0),
    float4(0.8570014, 0.01568673, 0.0, 0.0), float4(0.8294953, 0.02920511, 0.0, 0.0),
    float4(0.7943081, 0.05128451, 0.0, 0.0), float4(0.7582588, 0.08460575, 0.0, 0.0),
    float4(0.7424756, 0.1319555, 0.0, 0.0), float4(0.7849346, 0.1876262, 0.0, 0.0),
    // roughness 0.5542033
    float4(0.8713724, 3.438089e-05, 0.0, 0.0), float4(0.8709469, 4.11097e-05, 0.0, 0.0),
    float4(0.8696549, 6.491656e-05, 0.0, 0.0), float4(0.8674336, 0.0001185952, 0.0, 0.0),
    float4(0.8642191, 0.0002312869, 0.0, 0.0), float4(0.8598114, 0.0004631259, 0.0, 0.0),
    float4(0.8539877, 0.000933606, 0.0, 0.0), float4(0.8464431, 0.001869636, 0.0, 0.0),
    float4(0.8367899, 0.003678575, 0.0, 0.0), float4(0.824507, 0.007046266, 0.0, 0.0),
    float4(0.8090471, 0.01304093, 0.0, 0.0), float4(0.7908533, 0.02317337, 0.0, 0.0),
    float4(0.7721764, 0.03940272, 0.0, 0.0), float4(0.7596046, 0.06414956, 0.0, 0.0),
    float4(0.7684672, 0.100879, 0.0, 0.0), float4(0.8228861, 0.1467538, 0.0, 0.0),
    // roughness 0.6178885
    float4(0.804008, 4.135692e-05, 0.0, 0.0), float4(0.8035769, 4.895713e-05, 0.0, 0.0),
    float4(0.8022905, 7.541658e-05, 0.0, 0.0), float4(0.8001068, 0.000133218, 0.0, 0.0),
    float4(0.7970036, 0.0002494256, 0.0, 0.0), float4(0.7929692, 0.0004765479, 0.0, 0.0),
    float4(0.7879325, 0.0009126594, 0.0, 0.0), float4(0.7818345, 0.001732093, 0.0, 0.0),
    float4(0.7747481, 0.00323198, 0.0, 0.0), float4(0.7668186, 0.005894827, 0.0, 0.0),
    float4(0.7585139, 0.01045798, 0.0, 0.0), float4(0.7511525, 0.01799946, 0.0, 0.0),
    float4(0.7476249, 0.03002487, 0.0, 0.0), float4(0.7536043, 0.04872109, 0.0, 0.0),
    float4(0.7813336, 0.07763606, 0.0, 0.0), float4(0.848439, 0.1160648, 0.0, 0.0),
    // roughness 0.6815738
    float4(0.722977, 4.594491e-05, 0.0, 0.0), float4(0.7226764, 5.378592e-05, 0.0, 0.0),
    float4(0.721776, 8.061041e-05, 0.0, 0.0), float4(0.72032, 0.0001376252, 0.0, 0.0),
    float4(0.7183292, 0.0002478484, 0.0, 0.0), float4(0.7159178, 0.0004543137, 0.0, 0.0),
    float4(0.7131931, 0.0008323943, 0.0, 0.0), float4(0.7103588, 0.001512368, 0.0, 0.0),
    float4(0.7077532, 0.002707532, 0.0, 0.0), float4(0.7059835, 0.004759745, 0.0, 0.0),
    float4(0.7059352, 0.008197786, 0.0, 0.0), float4(0.7092705, 0.01382175, 0.0, 0.0),
    float4(0.7188607, 0.02284938, 0.0, 0.0), float4(0.7399119, 0.03720909, 0.0, 0.0),
    float4(0.7829584, 0.06033615, 0.0, 0.0), float4(0.864445, 0.09306819, 0.0, 0.0),
    // roughness 0.745259
    float4(0.6336425, 4.762965e-05, 0.0, 0.0), float4(0.6335889, 5.512605e-05, 0.0, 0.0),
    float4(0.6334515, 8.041022e-05, 0.0, 0.0), float4(0.6332852, 0.0001327304, 0.0, 0.0),
    float4(0.633193, 0.0002306654, 0.0, 0.0), float4(0.6333494, 0.000407525, 0.0, 0.0),
    float4(0.6340038, 0.000720364, 0.0, 0.0), float4(0.6354819, 0.001264052, 0.0, 0.0),
    float4(0.6382922, 0.002192887, 0.0, 0.0), float4(0.6431815, 0.003754417, 0.0, 0.0),
    float4(0.6512491, 0.006339038, 0.0, 0.0), float4(0.664304, 0.01056555, 0.0, 0.0),
    float4(0.6851371, 0.01742917, 0.0, 0.0), float4(0.7187878, 0.02862523, 0.0, 0.0),
    float4(0.7767653, 0.04741229, 0.0, 0.0), float4(0.8732539, 0.0758195, 0.0, 0.0),
    // roughness 0.8089443
    float4(0.5424296, 4.65493e-05, 0.0, 0.0), float4(0.5426829, 5.329327e-05, 0.0, 0.0),
    float4(0.5434614, 7.574165e-05, 0.0, 0.0), float4(0.5448432, 0.0001212015, 0.0, 0.0),
    float4(0.5469641, 0.0002040703, 0.0, 0.0), float4(0.5500268, 0.0003494351, 0.0, 0.0),
    float4(0.5543151, 0.0005996396, 0.0, 0.0), float4(0.560228, 0.001024104, 0.0, 0.0),
    float4(0.5683734, 0.001736501, 0.0, 0.0), float4(0.5795374, 0.002918727, 0.0, 0.0),
    float4(0.5949032, 0.004867827, 0.0, 0.0), float4(0.6162781, 0.008070704, 0.0, 0.0),
    float4(0.6467081, 0.01335662, 0.0, 0.0), float4(0.6915555, 0.02221232, 0.0, 0.0),
    float4(0.7635568, 0.03771026, 0.0, 0.0), float4(0.8802415, 0.06279706, 0.0, 0.0),
    // roughness 0.8726295
    float4(0.4551401, 4.332029e-05, 0.0, 0.0), float4(0.455674, 4.90955e-05, 0.0, 0.0),
    float4(0.45731, 6.815874e-05, 0.0, 0.0), float4(0.4601203, 0.0001060742, 0.0, 0.0),
    float4(0.4642467, 0.000173709, 0.0, 0.0), float4(0.4699137, 0.0002899292, 0.0, 0.0),
    float4(0.4774282, 0.0004859708, 0.0, 0.0), float4(0.4872141, 0.0008131262, 0.0, 0.0),
    float4(0.4998558, 0.001355236, 0.0, 0.0), float4(0.5162499, 0.002250783, 0.0, 0.0),
    float4(0.5376696, 0.003728139, 0.0, 0.0), float4(0.5660235, 0.006177612, 0.0, 0.0),
    float4(0.6046435, 0.01029247, 0.0, 0.0), float4(0.6596768, 0.01738666, 0.0, 0.0),
    float4(0.7455974, 0.03035673, 0.0, 0.0), float4(0.8832002, 0.05291039, 0.0, 0.0),
    // roughness 0.9363148
    float4(0.3758829, 3.875421e-05, 0.0, 0.0), float4(0.3766277, 4.353787e-05, 0.0, 0.0),
    float4(0.3788868, 5.918908e-05, 0.0, 0.0), float4(0.3827463, 8.993073e-05, 0.0, 0.0),
    float4(0.3883537, 0.0001438852, 0.0, 0.0), float4(0.3959296, 0.0002350327, 0.0, 0.0),
    float4(0.4058023, 0.0003867073, 0.0, 0.0), float4(0.4184235, 0.0006371444, 0.0, 0.0),
    float4(0.4344344, 0.001049453, 0.0, 0.0), float4(0.4547694, 0.00172913, 0.0, 0.0),
    float4(0.4808409, 0.002856626, 0.0, 0.0), float4(0.5148088, 0.00474603, 0.0, 0.0),
    float4(0.5603855, 0.007982777, 0.0, 0.0), float4(0.624573, 0.01373135, 0.0, 0.0),
    float4(0.7241686, 0.02472632, 0.0, 0.0), float4(0.8830431, 0.04532383, 0.0, 0.0),
    // roughness 1.0
    float4(0.3068192, 3.36143e-05, 0.0, 0.0), float4(0.3076754, 3.747793e-05, 0.0, 0.0),
    float4(0.3102735, 5.004618e-05, 0.0, 0.0), float4(0.3147095, 7.449809e-05, 0.0, 0.0),
    float4(0.3211302, 0.0001168729, 0.0, 0.0), float4(0.3297914, 0.0001876863, 0.0, 0.0),
    float4(0.3410301, 0.0003042402, 0.0, 0.0), float4(0.3553643, 0.0004955664, 0.0, 0.0),
    float4(0.3734865, 0.0008095385, 0.0, 0.0), float4(0.3964434, 0.001327785, 0.0, 0.0),
    float4(0.4257898, 0.002193144, 0.0, 0.0), float4(0.4640229, 0.00366383, 0.0, 0.0),
    float4(0.5152667, 0.006232246, 0.0, 0.0), float4(0.5875647, 0.01093556, 0.0, 0.0),
    float4(0.6998211, 0.02036105, 0.0, 0.0), float4(0.880441, 0.03943454, 0.0, 0.0),
};
// Tent weight of grid line k at grid coordinate t (bilinear interpolation as a weighted sum).
float ltcTent(float t, float k) { return max(1.0 - abs(t - k), 0.0); }
// The tables at grid coordinates (x along roughness, y along the view cosine), both in [0, kLtcSize - 1].
// Only columns (y) of non-zero weight are read, and the branch is on y alone: x is often a block constant,
// and a branch on block values alone makes lavapipe recompile the shader per draw (docs/quad-light.md).
void ltcBilinear(float x, float y, out float4 inverse, out float4 magnitude) {
    float x0 = ltcTent(x, 0.0);
    float x1 = ltcTent(x, 1.0);
    float x2 = ltcTent(x, 2.0);
    float x3 = ltcTent(x, 3.0);
    float x4 = ltcTent(x, 4.0);
    float x5 = ltcTent(x, 5.0);
    float x6 = ltcTent(x, 6.0);
    float x7 = ltcTent(x, 7.0);
    float x8 = ltcTent(x, 8.0);
    float x9 = ltcTent(x, 9.0);
    float x10 = ltcTent(x, 10.0);
    float x11 = ltcTent(x, 11.0);
    float x12 = ltcTent(x, 12.0);
    float x13 = ltcTent(x, 13.0);
    float x14 = ltcTent(x, 14.0);
    float x15 = ltcTent(x, 15.0);
    inverse = float4(0, 0, 0, 0);
    magnitude = float4(0, 0, 0, 0);
    float w;
    w = ltcTent(y, 0.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[0] + x1 * kLtcInverse[16] + x2 * kLtcInverse[32] + x3 * kLtcInverse[48] +
            x4 * kLtcInverse[64] + x5 * kLtcInverse[80] + x6 * kLtcInverse[96] + x7 * kLtcInverse[112] +
            x8 * kLtcInverse[128] + x9 * kLtcInverse[144] + x10 * kLtcInverse[160] + x11 * kLtcInverse[176] +
            x12 * kLtcInverse[192] + x13 * kLtcInverse[208] + x14 * kLtcInverse[224] + x15 * kLtcInverse[240]);
        magnitude += w * (x0 * kLtcMagnitude[0] + x1 * kLtcMagnitude[16] + x2 * kLtcMagnitude[32] + x3 * kLtcMagnitude[48] +
            x4 * kLtcMagnitude[64] + x5 * kLtcMagnitude[80] + x6 * kLtcMagnitude[96] + x7 * kLtcMagnitude[112] +
            x8 * kLtcMagnitude[128] + x9 * kLtcMagnitude[144] + x10 * kLtcMagnitude[160] + x11 * kLtcMagnitude[176] +
            x12 * kLtcMagnitude[192] + x13 * kLtcMagnitude[208] + x14 * kLtcMagnitude[224] + x15 * kLtcMagnitude[240]);
    }
    w = ltcTent(y, 1.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[1] + x1 * kLtcInverse[17] + x2 * kLtcInverse[33] + x3 * kLtcInverse[49] +
            x4 * kLtcInverse[65] + x5 * kLtcInverse[81] + x6 * kLtcInverse[97] + x7 * kLtcInverse[113] +
            x8 * kLtcInverse[129] + x9 * kLtcInverse[145] + x10 * kLtcInverse[161] + x11 * kLtcInverse[177] +
            x12 * kLtcInverse[193] + x13 * kLtcInverse[209] + x14 * kLtcInverse[225] + x15 * kLtcInverse[241]);
        magnitude += w * (x0 * kLtcMagnitude[1] + x1 * kLtcMagnitude[17] + x2 * kLtcMagnitude[33] + x3 * kLtcMagnitude[49] +
            x4 * kLtcMagnitude[65] + x5 * kLtcMagnitude[81] + x6 * kLtcMagnitude[97] + x7 * kLtcMagnitude[113] +
            x8 * kLtcMagnitude[129] + x9 * kLtcMagnitude[145] + x10 * kLtcMagnitude[161] + x11 * kLtcMagnitude[177] +
            x12 * kLtcMagnitude[193] + x13 * kLtcMagnitude[209] + x14 * kLtcMagnitude[225] + x15 * kLtcMagnitude[241]);
    }
    w = ltcTent(y, 2.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[2] + x1 * kLtcInverse[18] + x2 * kLtcInverse[34] + x3 * kLtcInverse[50] +
            x4 * kLtcInverse[66] + x5 * kLtcInverse[82] + x6 * kLtcInverse[98] + x7 * kLtcInverse[114] +
            x8 * kLtcInverse[130] + x9 * kLtcInverse[146] + x10 * kLtcInverse[162] + x11 * kLtcInverse[178] +
            x12 * kLtcInverse[194] + x13 * kLtcInverse[210] + x14 * kLtcInverse[226] + x15 * kLtcInverse[242]);
        magnitude += w * (x0 * kLtcMagnitude[2] + x1 * kLtcMagnitude[18] + x2 * kLtcMagnitude[34] + x3 * kLtcMagnitude[50] +
            x4 * kLtcMagnitude[66] + x5 * kLtcMagnitude[82] + x6 * kLtcMagnitude[98] + x7 * kLtcMagnitude[114] +
            x8 * kLtcMagnitude[130] + x9 * kLtcMagnitude[146] + x10 * kLtcMagnitude[162] + x11 * kLtcMagnitude[178] +
            x12 * kLtcMagnitude[194] + x13 * kLtcMagnitude[210] + x14 * kLtcMagnitude[226] + x15 * kLtcMagnitude[242]);
    }
    w = ltcTent(y, 3.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[3] + x1 * kLtcInverse[19] + x2 * kLtcInverse[35] + x3 * kLtcInverse[51] +
            x4 * kLtcInverse[67] + x5 * kLtcInverse[83] + x6 * kLtcInverse[99] + x7 * kLtcInverse[115] +
            x8 * kLtcInverse[131] + x9 * kLtcInverse[147] + x10 * kLtcInverse[163] + x11 * kLtcInverse[179] +
            x12 * kLtcInverse[195] + x13 * kLtcInverse[211] + x14 * kLtcInverse[227] + x15 * kLtcInverse[243]);
        magnitude += w * (x0 * kLtcMagnitude[3] + x1 * kLtcMagnitude[19] + x2 * kLtcMagnitude[35] + x3 * kLtcMagnitude[51] +
            x4 * kLtcMagnitude[67] + x5 * kLtcMagnitude[83] + x6 * kLtcMagnitude[99] + x7 * kLtcMagnitude[115] +
            x8 * kLtcMagnitude[131] + x9 * kLtcMagnitude[147] + x10 * kLtcMagnitude[163] + x11 * kLtcMagnitude[179] +
            x12 * kLtcMagnitude[195] + x13 * kLtcMagnitude[211] + x14 * kLtcMagnitude[227] + x15 * kLtcMagnitude[243]);
    }
    w = ltcTent(y, 4.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[4] + x1 * kLtcInverse[20] + x2 * kLtcInverse[36] + x3 * kLtcInverse[52] +
            x4 * kLtcInverse[68] + x5 * kLtcInverse[84] + x6 * kLtcInverse[100] + x7 * kLtcInverse[116] +
            x8 * kLtcInverse[132] + x9 * kLtcInverse[148] + x10 * kLtcInverse[164] + x11 * kLtcInverse[180] +
            x12 * kLtcInverse[196] + x13 * kLtcInverse[212] + x14 * kLtcInverse[228] + x15 * kLtcInverse[244]);
        magnitude += w * (x0 * kLtcMagnitude[4] + x1 * kLtcMagnitude[20] + x2 * kLtcMagnitude[36] + x3 * kLtcMagnitude[52] +
            x4 * kLtcMagnitude[68] + x5 * kLtcMagnitude[84] + x6 * kLtcMagnitude[100] + x7 * kLtcMagnitude[116] +
            x8 * kLtcMagnitude[132] + x9 * kLtcMagnitude[148] + x10 * kLtcMagnitude[164] + x11 * kLtcMagnitude[180] +
            x12 * kLtcMagnitude[196] + x13 * kLtcMagnitude[212] + x14 * kLtcMagnitude[228] + x15 * kLtcMagnitude[244]);
    }
    w = ltcTent(y, 5.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[5] + x1 * kLtcInverse[21] + x2 * kLtcInverse[37] + x3 * kLtcInverse[53] +
            x4 * kLtcInverse[69] + x5 * kLtcInverse[85] + x6 * kLtcInverse[101] + x7 * kLtcInverse[117] +
            x8 * kLtcInverse[133] + x9 * kLtcInverse[149] + x10 * kLtcInverse[165] + x11 * kLtcInverse[181] +
            x12 * kLtcInverse[197] + x13 * kLtcInverse[213] + x14 * kLtcInverse[229] + x15 * kLtcInverse[245]);
        magnitude += w * (x0 * kLtcMagnitude[5] + x1 * kLtcMagnitude[21] + x2 * kLtcMagnitude[37] + x3 * kLtcMagnitude[53] +
            x4 * kLtcMagnitude[69] + x5 * kLtcMagnitude[85] + x6 * kLtcMagnitude[101] + x7 * kLtcMagnitude[117] +
            x8 * kLtcMagnitude[133] + x9 * kLtcMagnitude[149] + x10 * kLtcMagnitude[165] + x11 * kLtcMagnitude[181] +
            x12 * kLtcMagnitude[197] + x13 * kLtcMagnitude[213] + x14 * kLtcMagnitude[229] + x15 * kLtcMagnitude[245]);
    }
    w = ltcTent(y, 6.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[6] + x1 * kLtcInverse[22] + x2 * kLtcInverse[38] + x3 * kLtcInverse[54] +
            x4 * kLtcInverse[70] + x5 * kLtcInverse[86] + x6 * kLtcInverse[102] + x7 * kLtcInverse[118] +
            x8 * kLtcInverse[134] + x9 * kLtcInverse[150] + x10 * kLtcInverse[166] + x11 * kLtcInverse[182] +
            x12 * kLtcInverse[198] + x13 * kLtcInverse[214] + x14 * kLtcInverse[230] + x15 * kLtcInverse[246]);
        magnitude += w * (x0 * kLtcMagnitude[6] + x1 * kLtcMagnitude[22] + x2 * kLtcMagnitude[38] + x3 * kLtcMagnitude[54] +
            x4 * kLtcMagnitude[70] + x5 * kLtcMagnitude[86] + x6 * kLtcMagnitude[102] + x7 * kLtcMagnitude[118] +
            x8 * kLtcMagnitude[134] + x9 * kLtcMagnitude[150] + x10 * kLtcMagnitude[166] + x11 * kLtcMagnitude[182] +
            x12 * kLtcMagnitude[198] + x13 * kLtcMagnitude[214] + x14 * kLtcMagnitude[230] + x15 * kLtcMagnitude[246]);
    }
    w = ltcTent(y, 7.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[7] + x1 * kLtcInverse[23] + x2 * kLtcInverse[39] + x3 * kLtcInverse[55] +
            x4 * kLtcInverse[71] + x5 * kLtcInverse[87] + x6 * kLtcInverse[103] + x7 * kLtcInverse[119] +
            x8 * kLtcInverse[135] + x9 * kLtcInverse[151] + x10 * kLtcInverse[167] + x11 * kLtcInverse[183] +
            x12 * kLtcInverse[199] + x13 * kLtcInverse[215] + x14 * kLtcInverse[231] + x15 * kLtcInverse[247]);
        magnitude += w * (x0 * kLtcMagnitude[7] + x1 * kLtcMagnitude[23] + x2 * kLtcMagnitude[39] + x3 * kLtcMagnitude[55] +
            x4 * kLtcMagnitude[71] + x5 * kLtcMagnitude[87] + x6 * kLtcMagnitude[103] + x7 * kLtcMagnitude[119] +
            x8 * kLtcMagnitude[135] + x9 * kLtcMagnitude[151] + x10 * kLtcMagnitude[167] + x11 * kLtcMagnitude[183] +
            x12 * kLtcMagnitude[199] + x13 * kLtcMagnitude[215] + x14 * kLtcMagnitude[231] + x15 * kLtcMagnitude[247]);
    }
    w = ltcTent(y, 8.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[8] + x1 * kLtcInverse[24] + x2 * kLtcInverse[40] + x3 * kLtcInverse[56] +
            x4 * kLtcInverse[72] + x5 * kLtcInverse[88] + x6 * kLtcInverse[104] + x7 * kLtcInverse[120] +
            x8 * kLtcInverse[136] + x9 * kLtcInverse[152] + x10 * kLtcInverse[168] + x11 * kLtcInverse[184] +
            x12 * kLtcInverse[200] + x13 * kLtcInverse[216] + x14 * kLtcInverse[232] + x15 * kLtcInverse[248]);
        magnitude += w * (x0 * kLtcMagnitude[8] + x1 * kLtcMagnitude[24] + x2 * kLtcMagnitude[40] + x3 * kLtcMagnitude[56] +
            x4 * kLtcMagnitude[72] + x5 * kLtcMagnitude[88] + x6 * kLtcMagnitude[104] + x7 * kLtcMagnitude[120] +
            x8 * kLtcMagnitude[136] + x9 * kLtcMagnitude[152] + x10 * kLtcMagnitude[168] + x11 * kLtcMagnitude[184] +
            x12 * kLtcMagnitude[200] + x13 * kLtcMagnitude[216] + x14 * kLtcMagnitude[232] + x15 * kLtcMagnitude[248]);
    }
    w = ltcTent(y, 9.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[9] + x1 * kLtcInverse[25] + x2 * kLtcInverse[41] + x3 * kLtcInverse[57] +
            x4 * kLtcInverse[73] + x5 * kLtcInverse[89] + x6 * kLtcInverse[105] + x7 * kLtcInverse[121] +
            x8 * kLtcInverse[137] + x9 * kLtcInverse[153] + x10 * kLtcInverse[169] + x11 * kLtcInverse[185] +
            x12 * kLtcInverse[201] + x13 * kLtcInverse[217] + x14 * kLtcInverse[233] + x15 * kLtcInverse[249]);
        magnitude += w * (x0 * kLtcMagnitude[9] + x1 * kLtcMagnitude[25] + x2 * kLtcMagnitude[41] + x3 * kLtcMagnitude[57] +
            x4 * kLtcMagnitude[73] + x5 * kLtcMagnitude[89] + x6 * kLtcMagnitude[105] + x7 * kLtcMagnitude[121] +
            x8 * kLtcMagnitude[137] + x9 * kLtcMagnitude[153] + x10 * kLtcMagnitude[169] + x11 * kLtcMagnitude[185] +
            x12 * kLtcMagnitude[201] + x13 * kLtcMagnitude[217] + x14 * kLtcMagnitude[233] + x15 * kLtcMagnitude[249]);
    }
    w = ltcTent(y, 10.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[10] + x1 * kLtcInverse[26] + x2 * kLtcInverse[42] + x3 * kLtcInverse[58] +
            x4 * kLtcInverse[74] + x5 * kLtcInverse[90] + x6 * kLtcInverse[106] + x7 * kLtcInverse[122] +
            x8 * kLtcInverse[138] + x9 * kLtcInverse[154] + x10 * kLtcInverse[170] + x11 * kLtcInverse[186] +
            x12 * kLtcInverse[202] + x13 * kLtcInverse[218] + x14 * kLtcInverse[234] + x15 * kLtcInverse[250]);
        magnitude += w * (x0 * kLtcMagnitude[10] + x1 * kLtcMagnitude[26] + x2 * kLtcMagnitude[42] + x3 * kLtcMagnitude[58] +
            x4 * kLtcMagnitude[74] + x5 * kLtcMagnitude[90] + x6 * kLtcMagnitude[106] + x7 * kLtcMagnitude[122] +
            x8 * kLtcMagnitude[138] + x9 * kLtcMagnitude[154] + x10 * kLtcMagnitude[170] + x11 * kLtcMagnitude[186] +
            x12 * kLtcMagnitude[202] + x13 * kLtcMagnitude[218] + x14 * kLtcMagnitude[234] + x15 * kLtcMagnitude[250]);
    }
    w = ltcTent(y, 11.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[11] + x1 * kLtcInverse[27] + x2 * kLtcInverse[43] + x3 * kLtcInverse[59] +
            x4 * kLtcInverse[75] + x5 * kLtcInverse[91] + x6 * kLtcInverse[107] + x7 * kLtcInverse[123] +
            x8 * kLtcInverse[139] + x9 * kLtcInverse[155] + x10 * kLtcInverse[171] + x11 * kLtcInverse[187] +
            x12 * kLtcInverse[203] + x13 * kLtcInverse[219] + x14 * kLtcInverse[235] + x15 * kLtcInverse[251]);
        magnitude += w * (x0 * kLtcMagnitude[11] + x1 * kLtcMagnitude[27] + x2 * kLtcMagnitude[43] + x3 * kLtcMagnitude[59] +
            x4 * kLtcMagnitude[75] + x5 * kLtcMagnitude[91] + x6 * kLtcMagnitude[107] + x7 * kLtcMagnitude[123] +
            x8 * kLtcMagnitude[139] + x9 * kLtcMagnitude[155] + x10 * kLtcMagnitude[171] + x11 * kLtcMagnitude[187] +
            x12 * kLtcMagnitude[203] + x13 * kLtcMagnitude[219] + x14 * kLtcMagnitude[235] + x15 * kLtcMagnitude[251]);
    }
    w = ltcTent(y, 12.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[12] + x1 * kLtcInverse[28] + x2 * kLtcInverse[44] + x3 * kLtcInverse[60] +
            x4 * kLtcInverse[76] + x5 * kLtcInverse[92] + x6 * kLtcInverse[108] + x7 * kLtcInverse[124] +
            x8 * kLtcInverse[140] + x9 * kLtcInverse[156] + x10 * kLtcInverse[172] + x11 * kLtcInverse[188] +
            x12 * kLtcInverse[204] + x13 * kLtcInverse[220] + x14 * kLtcInverse[236] + x15 * kLtcInverse[252]);
        magnitude += w * (x0 * kLtcMagnitude[12] + x1 * kLtcMagnitude[28] + x2 * kLtcMagnitude[44] + x3 * kLtcMagnitude[60] +
            x4 * kLtcMagnitude[76] + x5 * kLtcMagnitude[92] + x6 * kLtcMagnitude[108] + x7 * kLtcMagnitude[124] +
            x8 * kLtcMagnitude[140] + x9 * kLtcMagnitude[156] + x10 * kLtcMagnitude[172] + x11 * kLtcMagnitude[188] +
            x12 * kLtcMagnitude[204] + x13 * kLtcMagnitude[220] + x14 * kLtcMagnitude[236] + x15 * kLtcMagnitude[252]);
    }
    w = ltcTent(y, 13.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[13] + x1 * kLtcInverse[29] + x2 * kLtcInverse[45] + x3 * kLtcInverse[61] +
            x4 * kLtcInverse[77] + x5 * kLtcInverse[93] + x6 * kLtcInverse[109] + x7 * kLtcInverse[125] +
            x8 * kLtcInverse[141] + x9 * kLtcInverse[157] + x10 * kLtcInverse[173] + x11 * kLtcInverse[189] +
            x12 * kLtcInverse[205] + x13 * kLtcInverse[221] + x14 * kLtcInverse[237] + x15 * kLtcInverse[253]);
        magnitude += w * (x0 * kLtcMagnitude[13] + x1 * kLtcMagnitude[29] + x2 * kLtcMagnitude[45] + x3 * kLtcMagnitude[61] +
            x4 * kLtcMagnitude[77] + x5 * kLtcMagnitude[93] + x6 * kLtcMagnitude[109] + x7 * kLtcMagnitude[125] +
            x8 * kLtcMagnitude[141] + x9 * kLtcMagnitude[157] + x10 * kLtcMagnitude[173] + x11 * kLtcMagnitude[189] +
            x12 * kLtcMagnitude[205] + x13 * kLtcMagnitude[221] + x14 * kLtcMagnitude[237] + x15 * kLtcMagnitude[253]);
    }
    w = ltcTent(y, 14.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[14] + x1 * kLtcInverse[30] + x2 * kLtcInverse[46] + x3 * kLtcInverse[62] +
            x4 * kLtcInverse[78] + x5 * kLtcInverse[94] + x6 * kLtcInverse[110] + x7 * kLtcInverse[126] +
            x8 * kLtcInverse[142] + x9 * kLtcInverse[158] + x10 * kLtcInverse[174] + x11 * kLtcInverse[190] +
            x12 * kLtcInverse[206] + x13 * kLtcInverse[222] + x14 * kLtcInverse[238] + x15 * kLtcInverse[254]);
        magnitude += w * (x0 * kLtcMagnitude[14] + x1 * kLtcMagnitude[30] + x2 * kLtcMagnitude[46] + x3 * kLtcMagnitude[62] +
            x4 * kLtcMagnitude[78] + x5 * kLtcMagnitude[94] + x6 * kLtcMagnitude[110] + x7 * kLtcMagnitude[126] +
            x8 * kLtcMagnitude[142] + x9 * kLtcMagnitude[158] + x10 * kLtcMagnitude[174] + x11 * kLtcMagnitude[190] +
            x12 * kLtcMagnitude[206] + x13 * kLtcMagnitude[222] + x14 * kLtcMagnitude[238] + x15 * kLtcMagnitude[254]);
    }
    w = ltcTent(y, 15.0);
    if (w > 0.0) {
        inverse += w * (x0 * kLtcInverse[15] + x1 * kLtcInverse[31] + x2 * kLtcInverse[47] + x3 * kLtcInverse[63] +
            x4 * kLtcInverse[79] + x5 * kLtcInverse[95] + x6 * kLtcInverse[111] + x7 * kLtcInverse[127] +
            x8 * kLtcInverse[143] + x9 * kLtcInverse[159] + x10 * kLtcInverse[175] + x11 * kLtcInverse[191] +
            x12 * kLtcInverse[207] + x13 * kLtcInverse[223] + x14 * kLtcInverse[239] + x15 * kLtcInverse[255]);
        magnitude += w * (x0 * kLtcMagnitude[15] + x1 * kLtcMagnitude[31] + x2 * kLtcMagnitude[47] + x3 * kLtcMagnitude[63] +
            x4 * kLtcMagnitude[79] + x5 * kLtcMagnitude[95] + x6 * kLtcMagnitude[111] + x7 * kLtcMagnitude[127] +
            x8 * kLtcMagnitude[143] + x9 * kLtcMagnitude[159] + x10 * kLtcMagnitude[175] + x11 * kLtcMagnitude[191] +
            x12 * kLtcMagnitude[207] + x13 * kLtcMagnitude[223] + x14 * kLtcMagnitude[239] + x15 * kLtcMagnitude[255]);
    }
}
// END GENERATED LTC TABLE

// The table entry at (roughness, view cosine), bilinearly interpolated (both clamped to the fitted range).
void ltcLookup(float roughness, float cosTheta, out float4 inverse, out float4 magnitude) {
    float last = float(kLtcSize - 1);
    float x = saturate((roughness - kLtcMinRoughness) / (1.0 - kLtcMinRoughness)) * last;
    float y = sqrt(saturate(1.0 - max(cosTheta, kLtcMinCosine))) * last;
    ltcBilinear(x, y, inverse, magnitude);
}

// The integral over the quad of the normalized LTC lobe fitted to GGX at (roughness, view), in [0, 1], and
// the lobe's magnitude terms (A, B). A view below the horizon uses the grazing fit, as bxdf.slang clamps n.v.
float quadLtcGgxIntegral(float3 corners[4], SurfaceGeometry geom, float3 wo, float roughness,
                         out float2 magnitude) {
    magnitude = float2(0, 0);
    if (!quadFacesPoint(corners, geom.position)) return 0.0;
    float4 inverse;
    float4 mag;
    ltcLookup(roughness, dot(geom.normal, wo), inverse, mag);
    magnitude = mag.xy;
    float3x3 frame = quadShadingFrame(geom.normal, wo);
    float3 local[4];
    quadLocalCorners(corners, geom.position, frame, local);
    float3 transformed[4];
    for (int i = 0; i < 4; i++) {
        float3 v = local[i];
        transformed[i] = float3(inverse.x * v.x + inverse.y * v.z, v.y, inverse.z * v.x + inverse.w * v.z);
    }
    return max(quadClippedVectorIntegral(transformed).z, 0.0);
}

// ---------------------------------------------------------------------------------------------------------
// Free functions: the uber and preprocessor designs call these for their quad case, so every design
// computes the same thing.

// A Lambertian surface of the albedo lit by a quad of uniform radiance: exact (horizon clipping included).
float3 quadLightLambertian(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 albedo) {
    return albedo * radiance * quadFormFactor(corners, geom);
}

// The GGX lobe of bxdf.slang (Schlick Fresnel from f0, Smith height-correlated masking) lit by a quad,
// through the LTC fit: radiance * (integral of the fitted lobe over the quad) * (f0 * A + B).
float3 quadLightGgx(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 wo, GgxSpecular bxdf) {
    float2 magnitude;
    float integral = quadLtcGgxIntegral(corners, geom, wo, bxdf.roughness, magnitude);
    return radiance * integral * (bxdf.f0 * magnitude.x + float3(magnitude.y, magnitude.y, magnitude.y));
}

// The glTF metallic-roughness BRDF lit by a quad: the specular part through the LTC; the diffuse part's
// cosine integral exact, its (1 - F) weight taken at the quad's mean incident direction (the direction of
// the vector form factor), exact for small quads (docs/quad-light.md gives the error for large ones).
float3 quadLightMetallicRoughness(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 wo,
                                  MetallicRoughness bxdf) {
    GgxSpecular specular;
    specular.f0 = metallicF0(bxdf.baseColor, bxdf.metallic);
    specular.roughness = bxdf.roughness;
    float3 formFactor = quadVectorFormFactor(corners, geom);
    float3 meanIncident = safeNormalize(formFactor);
    float3 fresnel = schlickFresnel(specular.f0, halfVectorCosine(meanIncident, wo));
    float3 diffuse = (float3(1.0, 1.0, 1.0) - fresnel) * metallicDiffuseColor(bxdf.baseColor, bxdf.metallic);
    float cosineIntegral = max(dot(formFactor, geom.normal), 0.0);
    return diffuse * radiance * cosineIntegral + quadLightGgx(corners, radiance, geom, wo, specular);
}

// ---------------------------------------------------------------------------------------------------------
// The requirement, one extension per BxDF of bxdf.slang.

extension Lambertian : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightLambertian(light.corners, light.color * light.intensity, geom, albedo);
    }
};

extension GgxSpecular : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightGgx(light.corners, light.color * light.intensity, geom, wo, this);
    }
};

extension MetallicRoughness : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightMetallicRoughness(light.corners, light.color * light.intensity, geom, wo, this);
    }
};

// The diffuse-plus-GGX sum: each lobe integrates itself.
extension GlossyBxDF : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return diffuse.acceptQuadLight(light, geom, wo) + specular.acceptQuadLight(light, geom, wo);
    }
};
