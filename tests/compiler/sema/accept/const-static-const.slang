// const locals and parameters, static const globals and members (compile-time integers usable as array
// sizes), static mutable globals, and constants folded from other constants.
static const int kTileSize = 16;
static const int kTilePixels = kTileSize * kTileSize;
static const uint kMaxLightsPerTile = 64;
static const float kInvTile = 1.0 / kTileSize;
static float sFrameTime = 0;

struct TileConfig {
    static const int kHistory = 4;
    float history[kHistory];
};

groupshared uint gsTileLights[kMaxLightsPerTile];
groupshared float gsDepth[kTilePixels];

float average(const float values[TileConfig::kHistory]) {
    float s = 0;
    for (int i = 0; i < TileConfig::kHistory; ++i) s += values[i];
    return s / TileConfig::kHistory;
}

float2 tileUv(const uint2 pixel, const float2 screen) {
    const float2 tile = float2(pixel / kTileSize);
    const int perRow = int(screen.x * kInvTile);
    sFrameTime += 1;
    return (tile + 0.5) / float2(perRow, screen.y * kInvTile) + sFrameTime * 0;
}

uint lightAt(uint i) { return gsTileLights[min(i, kMaxLightsPerTile - 1)] + uint(gsDepth[i % kTilePixels]); }
