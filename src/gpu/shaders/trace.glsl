// The trace kernel: one invocation per pixel of one tile, adding samples [firstSample, endSample)
// of the view's stratified pattern to the pixel's sum in the film (rgba32f; a pass from sample 0
// starts it afresh), as src/render/renderer.cpp's renderPass does on the CPU.

layout(local_size_x = GROUP_WIDTH, local_size_y = GROUP_HEIGHT) in;
layout(rgba32f, binding = 0) uniform image2D film;

uniform ivec2 tileOrigin;       // the tile's top-left pixel
uniform ivec2 viewSize;         // the view's width and height in pixels
uniform int   firstSample;
uniform int   endSample;
uniform int   samplesPerPixel;  // the size of the pattern the samples come from

// The notes' pinhole camera (src/render/camera.h) with d = 1: the image-plane point of pixel
// position (px, py) is o + l + (px / W - 0.5) w right + (0.5 - py / H) h up. The offsets are
// added to l, not to o + l, so that a camera far from the origin loses no precision.
uniform vec3 cameraOrigin;      // o
uniform vec3 cameraLook;        // l, unit
uniform vec3 cameraHorizontal;  // w right
uniform vec3 cameraVertical;    // h up
uniform vec2 inverseViewSize;   // 1 / W, 1 / H
// The thin lens (src/render/camera.h): a sample's ray starts at a = o + lensRadius (x right + y up)
// for its lens point (x, y) of the unit disc, and passes through o + FocalDistance (x[i,j] - o).
uniform bool  cameraHasLens;
uniform vec3  cameraLensRight;   // lensRadius right
uniform vec3  cameraLensUp;      // lensRadius up
uniform float cameraFocalDistance;

Ray cameraRay(vec2 position, vec2 lens) {
    const vec3 d = cameraLook + (position.x * inverseViewSize.x - 0.5) * cameraHorizontal +
                   (0.5 - position.y * inverseViewSize.y) * cameraVertical;
    if (!cameraHasLens) return Ray(cameraOrigin, normalize(d));
    const vec3 start = lens.x * cameraLensRight + lens.y * cameraLensUp;  // a - o
    return Ray(cameraOrigin + start, normalize(cameraFocalDistance * d - start));
}

shared uint groupRays;

void main() {
    if (gl_LocalInvocationIndex == 0u) groupRays = 0u;
    barrier();
    const ivec2 pixel = tileOrigin + ivec2(gl_GlobalInvocationID.xy);
    uint rays = 0u;
    if (all(lessThan(pixel, viewSize))) {
        const uint index = uint(pixel.y) * uint(viewSize.x) + uint(pixel.x);
        vec3 sum = vec3(0.0);
        const uvec2 pixelKey = pixelPatternKey(index);
        // The lens points: stratified with the pixel's samples, in a pattern of their own.
        const uvec2 lensKey = derivedPatternKey(pixelKey, LENS_PATTERN, 0u);
        for (int s = firstSample; s < endSample; ++s) {
            const vec2 lens = cameraHasLens ? concentricDisc(stratifiedPoint(lensKey, s, samplesPerPixel)) : vec2(0.0);
            const Ray ray = cameraRay(vec2(pixel) + samplePosition(pixelKey, s, samplesPerPixel), lens);
            sum += radiance(ray, pixelKey, s, rays);
        }
        if (firstSample > 0) sum += imageLoad(film, pixel).rgb;
        imageStore(film, pixel, vec4(sum, 1.0));
    }
    // The group's rays in one atomic on the 64-bit count (low word, carry into the high one).
    atomicAdd(groupRays, rays);
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        const uint before = atomicAdd(rayCountLow, groupRays);
        if (before + groupRays < before) atomicAdd(rayCountHigh, 1u);
    }
}
