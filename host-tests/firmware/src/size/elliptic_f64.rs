//! Size probe: the elliptic kernel alone in f64. See docs/firmware.md.
#![no_std]
#![no_main]
#[path = "common.rs"]
mod common;
#[path = "scenes.rs"]
#[allow(dead_code)]
mod scenes;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        scenes::elliptic::<f64>();
    }
}
