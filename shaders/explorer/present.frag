#version 330 core
// The fractal area on the window: where a pixel has refined samples, their mean, faded in over u_fade
// seconds from when it was first drawn; elsewhere the last picture reprojected into this view where it
// can stand for it (explorer/reprojection.py), else the latest preview, scaled up (explorer/gl_view.py).
uniform sampler2D u_accum;
uniform sampler2D u_preview;
uniform vec2 u_size;          // the fractal area, in pixels
uniform ivec2 u_origin;       // the area's lower-left corner in the display
uniform vec2 u_preview_size;  // the part of the preview texture that holds the latest preview
uniform bool u_accumulating;  // false while moving: the accumulation is empty
uniform sampler2D u_drawn_at;
uniform float u_now;          // seconds, on the clock of drawn_at
uniform float u_fade;         // FADE_S
uniform sampler2D u_history;  // the reprojected picture: alpha 1 where it holds
uniform bool u_history_shown;
out vec4 colour;
void main() {
    vec2 at = gl_FragCoord.xy - vec2(u_origin);
    // the preview holds a column and a row more than its image, past the top and right edges: blended
    // with at its edges, as the linear blit that shows it while moving does
    vec2 p = clamp(at / u_size * u_preview_size, vec2(0.5), min(u_preview_size + 0.5, u_size - 0.5));
    vec3 preview = texture(u_preview, p / u_size).rgb;
    vec4 history = u_history_shown ? texelFetch(u_history, ivec2(at), 0) : vec4(0.0);
    bool held = history.a > 0.5;
    preview = held ? history.rgb : preview;
    vec4 a = u_accumulating ? texelFetch(u_accum, ivec2(at), 0) : vec4(0.0);
    // the fade hides the step from a coarse preview; from the reprojected picture there is none to hide
    float fade = held ? 1.0 : clamp((u_now - texelFetch(u_drawn_at, ivec2(at), 0).r) / u_fade, 0.0, 1.0);
    float shown = a.a > 0.0 ? fade : 0.0;
    colour = vec4(mix(preview, a.rgb / max(a.a, 1.0), shown), 1.0);
}
