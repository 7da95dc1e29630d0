// The compute slot's skinning (src/gpu/skinning.rs), run before the shadow and model passes:
// `skin` moves each vertex of a skinned mesh by its bone influences into the mesh's vertex
// buffer, which those passes read unchanged; `renormal` then recomputes a RENORMAL_ mesh's
// normals from the skinned positions and its model.adjb adjacency, as the game does every
// frame. The CPU twin is src/anim/skin.rs (skin) and load::model_folder::renormal.
//
// Group 0 changes per frame (the pose), group 1 per mesh (its source vertices, influences and
// the vertex buffer written).

// One bone of the pose: world × inverse rest world, and its normal matrix (inverse transpose,
// columns padded to vec4).
struct Bone {
    skinning: mat4x4<f32>,
    normal: mat4x4<f32>,
}

// The bind-pose attributes the skinning starts from each frame.
struct SourceVertex {
    position: vec4<f32>,
    normal: vec4<f32>,
    tangent: vec4<f32>,
}

// Up to the game's 4 influences a vertex (material_facts §9.3); unused slots weigh 0.
struct Influence {
    bones: vec4<u32>,
    weights: vec4<f32>,
}

struct SkinParams {
    vertex_count: u32,
    // The interleaved vertex's size in 4-byte words (gpu::mesh::Vertex); position, normal and
    // tangent are its first 10 words.
    stride: u32,
    bone_count: u32,
    _pad: u32,
}

@group(0) @binding(0) var<storage, read> bones: array<Bone>;
@group(1) @binding(0) var<uniform> params: SkinParams;
@group(1) @binding(1) var<storage, read> source: array<SourceVertex>;
@group(1) @binding(2) var<storage, read> influences: array<Influence>;
@group(1) @binding(3) var<storage, read_write> vertices: array<f32>;
// 18 indices a vertex (9 pairs, −1 = none), as model.adjb stores them, widened to i32.
@group(1) @binding(4) var<storage, read> adjacency: array<i32>;

fn store3(base: u32, v: vec3<f32>) {
    vertices[base] = v.x;
    vertices[base + 1u] = v.y;
    vertices[base + 2u] = v.z;
}

fn load_position(v: u32) -> vec3<f32> {
    let base = v * params.stride;
    return vec3<f32>(vertices[base], vertices[base + 1u], vertices[base + 2u]);
}

@compute @workgroup_size(64, 1, 1)
fn skin(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = id.x;
    if (v >= params.vertex_count) {
        return;
    }
    let src = source[v];
    let inf = influences[v];
    var m = mat4x4<f32>(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
    var nm = mat3x3<f32>(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    var weighted = false;
    for (var k = 0u; k < 4u; k++) {
        let w = inf.weights[k];
        if (w == 0.0) {
            continue;
        }
        weighted = true;
        let b = inf.bones[k];
        if (b < params.bone_count) {
            let bone = bones[b];
            m += bone.skinning * w;
            nm += mat3x3<f32>(bone.normal[0].xyz, bone.normal[1].xyz, bone.normal[2].xyz) * w;
        } else {
            // A bone the pose lacks counts as not moving (the CPU twin's identity).
            m += identity4() * w;
            nm += identity3() * w;
        }
    }
    // A vertex no influence names stays where it is.
    if (!weighted) {
        m = identity4();
        nm = identity3();
    }
    let base = v * params.stride;
    let p = m * vec4<f32>(src.position.xyz, 1.0);
    store3(base, p.xyz);
    store3(base + 3u, safe_normalize(nm * src.normal.xyz));
    let t = (m * vec4<f32>(src.tangent.xyz, 0.0)).xyz;
    store3(base + 6u, safe_normalize(t));
    vertices[base + 9u] = src.tangent.w;
}

fn identity4() -> mat4x4<f32> {
    return mat4x4<f32>(vec4<f32>(1.0, 0.0, 0.0, 0.0), vec4<f32>(0.0, 1.0, 0.0, 0.0),
                       vec4<f32>(0.0, 0.0, 1.0, 0.0), vec4<f32>(0.0, 0.0, 0.0, 1.0));
}

fn identity3() -> mat3x3<f32> {
    return mat3x3<f32>(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), vec3<f32>(0.0, 0.0, 1.0));
}

fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let l = length(v);
    if (l > 0.0) {
        return v / l;
    }
    return vec3<f32>(0.0);
}

// The sum of the adjacent faces' cross products, normalised (load::model_folder::renormal).
@compute @workgroup_size(64, 1, 1)
fn renormal(@builtin(global_invocation_id) id: vec3<u32>) {
    let v = id.x;
    if (v >= params.vertex_count) {
        return;
    }
    let p0 = load_position(v);
    var n = vec3<f32>(0.0);
    for (var k = 0u; k < 9u; k++) {
        let a = adjacency[v * 18u + 2u * k];
        let b = adjacency[v * 18u + 2u * k + 1u];
        if (a >= 0 && b >= 0 && u32(a) < params.vertex_count && u32(b) < params.vertex_count) {
            n += cross(load_position(u32(a)) - p0, load_position(u32(b)) - p0);
        }
    }
    store3(v * params.stride + 3u, safe_normalize(n));
}
