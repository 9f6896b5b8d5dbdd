// The cone pre-pass's blocks, shared by its entry (core/cone_main.glsl) and by the main pass that reads it
// (core/march.glsl under CONE_PREPASS). Block b holds the whole-image pixels b*K .. b*K+K-1 on each axis,
// counted from the image's lower left like u_tile_origin: a pixel's block, and what the pre-pass writes for
// it, depend on the pixel's place alone, never on the tiling (tiles, regions and the whole image agree).
uniform int u_cone_block;       // K, the block side in pixels ([quality] cone)
uniform ivec2 u_cone_origin;    // the block drawn into texel (0, 0) of this tile's pre-pass texture
uniform sampler2D u_cone_start; // main pass: the pre-pass texture (x: start distance, y: its DE evaluations)

// The block of the fragment being drawn, in the pre-pass texture drawn for this tile.
ivec2 cone_texel() {
    return ivec2(gl_FragCoord.xy + u_tile_origin) / u_cone_block - u_cone_origin;
}

// Main pass: the distance along its block's axis up to which no ray of the block meets the surface (nor
// comes within its hit epsilon of it). Each ray of the block reaches that axial distance no earlier than
// at the same ray length, so it may start there (SAFE_HUGE: it misses the bound).
real cone_start() {
    return real(texelFetch(u_cone_start, cone_texel(), 0).x);
}
