//FACETC-ARGS: -I tests/compiler/sema/accept/paper -entry forwardPass -stage fragment -specialize TexturedLambertian,SceneLights
// The paper's module set (tests/compiler/sema/accept/paper) with its forwardPass specialized for the scene it
// describes: a textured Lambertian material and the sun, sixteen point lights and a quad light in one type.
import material;
import forward_pass;
