// The 3D ring view's shaders: the lit ring, the translucent liner, and the
// blit of the offscreen image into egui's pass. WebGL2-compatible: vertex
// and uniform buffers and one sampled texture only.

struct Uniforms {
    view_proj: mat4x4<f32>,
    // eye position (xyz)
    eye: vec4<f32>,
    // direction towards the light (xyz), ambient share (w)
    light: vec4<f32>,
    // liner: alpha face-on (x), extra alpha at grazing angles (y)
    liner: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

struct VertexIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_scene(v: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = u.view_proj * vec4<f32>(v.pos, 1.0);
    out.world = v.pos;
    out.normal = v.normal;
    out.color = v.color;
    return out;
}

// The normal turned towards the eye (both sides of a surface are lit).
fn facing_normal(f: VertexOut) -> vec3<f32> {
    let view = normalize(u.eye.xyz - f.world);
    var n = normalize(f.normal);
    if (dot(n, view) < 0.0) {
        n = -n;
    }
    return n;
}

@fragment
fn fs_ring(f: VertexOut) -> @location(0) vec4<f32> {
    let view = normalize(u.eye.xyz - f.world);
    let n = facing_normal(f);
    let l = normalize(u.light.xyz);
    let diffuse = max(dot(n, l), 0.0);
    let h = normalize(l + view);
    let spec = 0.08 * pow(max(dot(n, h), 0.0), 60.0);
    let shade = u.light.w + (1.0 - u.light.w) * diffuse;
    return vec4<f32>(min(f.color.rgb * shade + vec3<f32>(spec), vec3<f32>(1.0)), 1.0);
}

@fragment
fn fs_liner(f: VertexOut) -> @location(0) vec4<f32> {
    let view = normalize(u.eye.xyz - f.world);
    let n = facing_normal(f);
    let c = clamp(dot(n, view), 0.0, 1.0);
    let grazing = (1.0 - c) * (1.0 - c) * (1.0 - c);
    let a = clamp(f.color.a * (u.liner.x + u.liner.y * grazing), 0.0, 1.0);
    return vec4<f32>(f.color.rgb, a);
}

struct BlitOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@group(0) @binding(1) var t_scene: texture_2d<f32>;
@group(0) @binding(2) var s_scene: sampler;

// One triangle that covers the viewport.
@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> BlitOut {
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    var out: BlitOut;
    out.clip = vec4<f32>(2.0 * x - 1.0, 2.0 * y - 1.0, 0.0, 1.0);
    out.uv = vec2<f32>(x, 1.0 - y);
    return out;
}

// egui's preferred (non-sRGB) target: the image's bytes go through as they are.
@fragment
fn fs_blit_gamma(b: BlitOut) -> @location(0) vec4<f32> {
    return vec4<f32>(textureSample(t_scene, s_scene, b.uv).rgb, 1.0);
}

// An sRGB target encodes on write: decode first.
@fragment
fn fs_blit_linear(b: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSample(t_scene, s_scene, b.uv).rgb;
    let lo = c / 12.92;
    let hi = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(hi, lo, c <= vec3<f32>(0.04045)), 1.0);
}
