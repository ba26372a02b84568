//! The cases. Each names a bundled preset, the size, `--set`-style
//! settings, an injected image or a generated model, and what must hold.

use crate::bench::VARIANTS;

/// A hostile image fed in as the `original` pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hostile {
    /// A smooth image with every seventh texel replaced by this value.
    Scattered(f32),
    /// A black image with one NaN texel in the middle.
    SingleNan,
    /// Every texel this value.
    Uniform(f32),
}

/// A generated OBJ model (written to a temporary file).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Geometry {
    DegenerateTriangles,
    ZeroNormals,
    DuplicateVertices,
    Huge,
    Tiny,
    OneTriangle,
}

impl Geometry {
    /// The OBJ text of the model.
    pub fn obj(self) -> String {
        let quad = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n";
        match self {
            Geometry::DegenerateTriangles => {
                format!("{quad}v 0 0 0\nv 0 0 0\nf 1 2 3\nf 1 3 4\nf 5 5 6\nf 1 1 1\nf 1 2 2\n")
            }
            Geometry::ZeroNormals => format!("{quad}vn 0 0 0\nvn 0 0 0\nf 1//1 2//1 3//2\nf 1//1 3//2 4//2\n"),
            Geometry::DuplicateVertices => format!("{quad}{quad}f 1 2 3\nf 5 7 8\nf 1 3 4\nf 5 6 7\n"),
            Geometry::Huge => {
                "v -1e20 -1e20 0\nv 1e20 -1e20 0\nv 1e20 1e20 0\nv -1e20 1e20 1e20\nf 1 2 3\nf 1 3 4\n".to_string()
            }
            Geometry::Tiny => {
                "v -1e-20 -1e-20 0\nv 1e-20 -1e-20 0\nv 1e-20 1e-20 0\nv -1e-20 1e-20 1e-20\nf 1 2 3\nf 1 3 4\n"
                    .to_string()
            }
            Geometry::OneTriangle => "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n".to_string(),
        }
    }
}

/// A comparison with an f64 reference that the case must pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Check {
    /// `bright` equals the f64 bright pass of the (sanitised) input.
    BrightPass { threshold: f64 },
    /// Every blur level is exactly zero.
    LevelsZero,
    /// `combine` equals `original`.
    CombineIsOriginal,
    /// Each named pass equals its input pass (an identity blur).
    BlurIsIdentity,
}

/// What the case must do.
#[derive(Clone, Debug, PartialEq)]
pub enum Expect {
    /// Render with every pass finite and in range.
    Render,
    /// Fail with a message containing this.
    Error(&'static str),
}

/// One stress case.
#[derive(Clone, Debug)]
pub struct StressCase {
    pub name: String,
    pub preset: &'static str,
    pub size: (u32, u32),
    pub settings: Vec<String>,
    pub input: Option<Hostile>,
    pub geometry: Option<Geometry>,
    /// A built-in model instead (`sphere:1000` is a million triangles).
    pub model: Option<&'static str>,
    pub check: Option<Check>,
    pub expect: Expect,
    /// Too slow for the bounded run in `cargo test`.
    pub heavy: bool,
}

impl StressCase {
    fn new(name: impl Into<String>, preset: &'static str) -> Self {
        Self {
            name: name.into(),
            preset,
            size: (48, 32),
            settings: Vec::new(),
            input: None,
            geometry: None,
            model: None,
            check: None,
            expect: Expect::Render,
            heavy: false,
        }
    }
    fn set(mut self, settings: &[&str]) -> Self {
        self.settings.extend(settings.iter().map(|s| s.to_string()));
        self
    }
    fn input(mut self, hostile: Hostile) -> Self {
        self.input = Some(hostile);
        self
    }
    fn check(mut self, check: Check) -> Self {
        self.check = Some(check);
        self
    }
}

/// Every case; `max_texture` is the device's largest texture side.
pub fn cases(max_texture: u32) -> Vec<StressCase> {
    let mut cases = Vec::new();
    let inputs: [(&str, Hostile, Option<Check>); 9] = [
        ("NaN texels", Hostile::Scattered(f32::NAN), Some(Check::BrightPass { threshold: 0.8 })),
        ("+inf texels", Hostile::Scattered(f32::INFINITY), None),
        ("-inf texels", Hostile::Scattered(f32::NEG_INFINITY), None),
        ("1e30 texels", Hostile::Scattered(1e30), None),
        ("70000 texels (beyond fp16)", Hostile::Scattered(70000.0), None),
        ("negative texels", Hostile::Scattered(-5.0), Some(Check::BrightPass { threshold: 0.8 })),
        ("denormal texels", Hostile::Scattered(1e-40), Some(Check::BrightPass { threshold: 0.8 })),
        ("one NaN texel in black", Hostile::SingleNan, Some(Check::LevelsZero)),
        ("all white at 1e4", Hostile::Uniform(1e4), Some(Check::BrightPass { threshold: 0.8 })),
    ];
    for method in VARIANTS {
        let setting = format!("bloom.method={}", method.name());
        for (label, hostile, check) in inputs {
            let mut case =
                StressCase::new(format!("{} / {label}", method.name()), "bloom.ron").set(&[&setting]).input(hostile);
            case.check = check;
            cases.push(case);
        }
    }
    let bloom = "bloom-gaussian.ron";
    let seed = "bloom-seed.ron";
    for (threshold, check) in [("0", None), ("1", Some(1.0)), ("1.5", Some(1.5)), ("-0.5", Some(-0.5))] {
        let mut case =
            StressCase::new(format!("threshold {threshold}"), bloom).set(&[&format!("bloom.threshold={threshold}")]);
        case.check = check.map(|threshold| Check::BrightPass { threshold });
        cases.push(case);
    }
    for distance in ["0", "10"] {
        let settings: Vec<String> = ["blur1_h", "blur1", "blur2_h", "blur2", "blur3_h", "blur3"]
            .iter()
            .map(|pass| format!("{pass}.sample_distance={distance}"))
            .collect();
        let case = StressCase::new(format!("sample_distance {distance}"), seed)
            .set(&settings.iter().map(String::as_str).collect::<Vec<_>>());
        cases.push(if distance == "0" { case.check(Check::BlurIsIdentity) } else { case });
    }
    // σ as fractions of the height: none, a tenth of a pixel here, the whole height.
    for sigma in ["0", "0.003", "1"] {
        let case =
            StressCase::new(format!("sigma {sigma}"), bloom).set(&[&format!("bloom.sigma={sigma},{sigma},{sigma}")]);
        cases.push(if sigma == "0" { case.check(Check::BlurIsIdentity) } else { case });
    }
    cases.push(StressCase::new("intensity 0", bloom).set(&["bloom.intensity=0"]).check(Check::CombineIsOriginal));
    cases.push(StressCase::new("intensity 1e6", bloom).set(&["bloom.intensity=1e6"]));
    for (name, settings) in [
        ("shininess 0", vec!["material.shininess=0"]),
        ("shininess 1e4", vec!["material.shininess=1e4"]),
        ("Ka Kd Ks negative", vec!["original.ka=-1", "original.kd=-0.5", "original.ks=-2"]),
        ("Ka Kd Ks above 1", vec!["original.ka=3", "original.kd=5", "original.ks=10"]),
        ("zero light direction", vec!["light.direction=0,0,0"]),
        ("camera distance 0", vec!["camera.distance=0"]),
        ("fov 0", vec!["camera.fov_y=0"]),
        ("fov 179", vec!["camera.fov_y=179"]),
        ("near equals far", vec!["camera.near=1", "camera.far=1"]),
    ] {
        cases.push(StressCase::new(name, bloom).set(&settings));
    }
    for preset in ["phong.ron", "gouraud.ron", "toon.ron"] {
        cases.push(
            StressCase::new(format!("{preset} with zero light and shininess 0"), preset)
                .set(&["light.direction=0,0,0", "material.shininess=0"]),
        );
    }
    cases.push(
        StressCase::new("toon with 0 levels and no outline", "toon.ron")
            .set(&["original.levels=0", "original.outline_width=0"]),
    );
    for geometry in [
        Geometry::DegenerateTriangles,
        Geometry::ZeroNormals,
        Geometry::DuplicateVertices,
        Geometry::Huge,
        Geometry::Tiny,
        Geometry::OneTriangle,
    ] {
        let mut case = StressCase::new(format!("geometry: {geometry:?}"), "phong.ron");
        case.geometry = Some(geometry);
        cases.push(case);
    }
    let mut million = StressCase::new("geometry: a million triangles (sphere:1000)", "phong.ron");
    million.model = Some("sphere:1000");
    million.heavy = true;
    cases.push(million);
    for (preset, size) in
        [("bloom.ron", (1, 1)), ("bloom-dual.ron", (1, 1)), ("bloom-seed.ron", (3, 2)), ("toon-bloom.ron", (3, 2))]
    {
        let mut case = StressCase::new(format!("{preset} at {}x{}", size.0, size.1), preset);
        case.size = size;
        cases.push(case);
    }
    let mut largest = StressCase::new(format!("phong at the largest texture, {max_texture}x4"), "phong.ron");
    largest.size = (max_texture, 4);
    cases.push(largest);
    let mut beyond =
        StressCase::new(format!("phong one beyond the largest texture, {}x4", max_texture + 1), "phong.ron");
    beyond.size = (max_texture + 1, 4);
    beyond.expect = Expect::Error("beyond this device's limit");
    cases.push(beyond);
    cases
}
