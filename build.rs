//! Link options of the `mdof` binary (not of the library, its tests or the Python
//! extension, which stay position-independent): linked as a fixed-address executable, the
//! dynamic loader has no relative relocations to apply at start-up (16,000 of them, writing
//! about 60 pages of tables of pointers at every run), so a process starts about 0.2 ms and
//! 60 page faults sooner. The price is that the executable's own image is not placed at a
//! random address (the libraries, the stack and the heap still are).
fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
