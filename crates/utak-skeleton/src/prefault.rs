//! Fresh pages faulted in on a spare core.
//!
//! A skeleton computed in a fresh process (or past what [`crate::pool`] holds) allocates its
//! big arrays afresh, and every 4 KiB page of them is a page fault when first written: on a
//! 4096² image about 130 000 faults, a sixth of the job, all on the computing thread. Inside
//! [`prefaulted`], every fresh buffer of at least [`MIN_BYTES`] taken from the pool is handed
//! at once to a helper thread that asks the kernel to map all its pages
//! (`madvise(MADV_POPULATE_WRITE)`, Linux 5.14 and later), so that the computing thread mostly
//! finds them mapped. The kernel zero-fills a page it maps, as the first write would have,
//! and leaves pages already mapped alone, so the helper changes no memory the program can
//! see: the result is the same with or without it. Elsewhere than on Linux, or where the
//! call is refused, nothing happens.
//!
//! It pays only when a core is idle while the skeleton runs (SHAPE's planner, whose second
//! thread finishes its distance transform early); on a busy machine the helper competes
//! with the work. It is off unless asked for.
//!
//! ```
//! use utak_skeleton::{prefault, Skeleton, Options};
//! let sk = prefault::prefaulted(|| Skeleton::compute_labels(&vec![0; 1500 * 1500], 1500, 1500, Options::default()));
//! assert_eq!(sk.unwrap().holes(), 0);
//! ```
use std::cell::RefCell;
use std::thread::JoinHandle;

/// Buffers smaller than this are left to fault on their own (a helper thread costs tens of
/// microseconds; 4 MiB is a thousand faults).
pub const MIN_BYTES: usize = 4 << 20;

thread_local! {
    /// The helpers started inside [`prefaulted`] on this thread (`None` outside it).
    static HELPERS: RefCell<Option<Vec<JoinHandle<()>>>> = const { RefCell::new(None) };
}

/// Joins the helpers when [`prefaulted`] returns or unwinds, so that none outlives the scope.
/// A buffer freed inside the scope while its helper still runs is no harm either: the kernel
/// then refuses the unmapped range, or maps pages of whatever was mapped there since, which
/// changes no contents.
struct Scope {
    outer: bool,
}

impl Drop for Scope {
    fn drop(&mut self) {
        if self.outer {
            let helpers = HELPERS.with(|h| h.borrow_mut().take()).unwrap_or_default();
            for h in helpers {
                // A helper only calls `madvise`; a panic there is not the caller's to see.
                let _ = h.join();
            }
        }
    }
}

/// Run `f` with the fresh buffers it takes from this thread's pool faulted in by helper
/// threads (see the module's documentation). Nested calls join the outer one.
///
/// ```
/// let n = utak_skeleton::prefault::prefaulted(|| 6 * 7);
/// assert_eq!(n, 42);
/// ```
pub fn prefaulted<R>(f: impl FnOnce() -> R) -> R {
    let outer = HELPERS.with(|h| {
        let mut h = h.borrow_mut();
        let outer = h.is_none();
        if outer {
            *h = Some(Vec::new());
        }
        outer
    });
    let _scope = Scope { outer };
    f()
}

/// A freshly allocated buffer (its pages not yet written): inside [`prefaulted`], have a
/// helper map its pages.
pub(crate) fn fresh<T>(v: Vec<T>) -> Vec<T> {
    let bytes = v.capacity() * std::mem::size_of::<T>();
    #[cfg(test)]
    tests::FRESH.with(|f| f.set(f.get() + bytes));
    if bytes >= MIN_BYTES {
        HELPERS.with(|h| {
            if let Some(helpers) = h.borrow_mut().as_mut() {
                // Join the helpers already done, so that a long scope (many skeletons with
                // the pool off) does not pile up finished threads.
                let (done, running): (Vec<_>, Vec<_>) = helpers.drain(..).partition(|j| j.is_finished());
                *helpers = running;
                for j in done {
                    let _ = j.join();
                }
                if let Some(job) = populate(v.as_ptr() as usize, bytes) {
                    helpers.push(job);
                }
            }
        });
    }
    v
}

/// Inside [`prefaulted`], take into this thread's pool ([`crate::pool`]) the buffers that a
/// serial 8-connected skeleton of a `w x h` image is about to take fresh, and have one
/// helper map their pages in the order the skeleton first writes them: the pages are then
/// mapped while the skeleton works on the ones before, not when it first writes each
/// (SHAPE's planner, whose second core is free part of the time). Buffers the pool holds
/// already are not taken again; outside [`prefaulted`], and for images under about half a
/// million cells (buffers of under [`MIN_BYTES`]), nothing happens. The skeleton computed is
/// the same either way.
///
/// ```
/// use utak_skeleton::{prefault, Options, Skeleton};
/// let sk = prefault::prefaulted(|| {
///     prefault::skeleton_ahead(1200, 900);
///     Skeleton::compute_labels(&vec![0; 1200 * 900], 1200, 900, Options::default())
/// });
/// assert_eq!(sk.unwrap().holes(), 0);
/// ```
pub fn skeleton_ahead(w: usize, h: usize) {
    let (pw, ph) = (w + 2 * crate::grid::PAD, h + 2 * crate::grid::PAD);
    let n = pw * ph;
    if HELPERS.with(|h| h.borrow().is_none()) || n < MIN_BYTES / 8 {
        return;
    }
    use crate::pool::reserve;
    let mut fresh = Vec::new();
    // In the order of first writes: the scans' heights, contacts and exact heights, the
    // ridge masks, the coarse pass's order and state, the half-grid. The labels, written
    // at once, are left to fault where they are written.
    reserve::<f64>(n, 1, &mut fresh);
    reserve::<u32>(n, 1, &mut fresh);
    reserve::<u16>(n, 2, &mut fresh);
    reserve::<bool>(n, 3, &mut fresh);
    reserve::<u8>(n, 1, &mut fresh);
    reserve::<u8>((2 * pw - 1) * (2 * ph - 1), 1, &mut fresh);
    HELPERS.with(|h| {
        if let Some(helpers) = h.borrow_mut().as_mut() {
            if let Some(job) = populate_all(fresh.into_iter().map(whole_pages).collect()) {
                helpers.push(job);
            }
        }
    });
}

const PAGE: usize = 4096;

/// The whole pages of `[start, start + bytes)`, as `[a, b)` (`a == b` when none).
fn whole_pages((start, bytes): (usize, usize)) -> (usize, usize) {
    let a = start.div_ceil(PAGE) * PAGE;
    (a, ((start + bytes) / PAGE * PAGE).max(a))
}

/// Start a helper mapping the whole pages of `[start, start + bytes)`.
fn populate(start: usize, bytes: usize) -> Option<JoinHandle<()>> {
    populate_all(vec![whole_pages((start, bytes))])
}

/// Start a helper mapping the pages `[a, b)` of each range in turn (page-aligned).
#[cfg(target_os = "linux")]
fn populate_all(ranges: Vec<(usize, usize)>) -> Option<JoinHandle<()>> {
    let pages: Vec<(usize, usize)> = ranges.into_iter().filter(|&(a, b)| b > a).collect();
    if pages.is_empty() {
        return None;
    }
    std::thread::Builder::new()
        .name("utak-prefault".into())
        .spawn(move || {
            for (a, b) in pages {
                // SAFETY: `madvise` reads no memory of ours and writes none that the program
                // can observe: it maps zero-filled pages where none are mapped yet (what the
                // first write would do) and leaves mapped ones as they are. Should the buffer
                // be freed meanwhile, the range is unmapped (refused) or mapped anew, and the
                // same holds. An error (an old kernel, memory short) only means the pages
                // fault later.
                unsafe {
                    libc::madvise(a as *mut libc::c_void, b - a, libc::MADV_POPULATE_WRITE);
                }
            }
        })
        .ok()
}

#[cfg(not(target_os = "linux"))]
fn populate_all(_ranges: Vec<(usize, usize)>) -> Option<JoinHandle<()>> {
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        /// Bytes of fresh buffers this thread has taken (`fresh`).
        pub(super) static FRESH: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

    #[test]
    fn helpers_start_only_inside_the_scope_and_are_joined() {
        let count = || HELPERS.with(|h| h.borrow().as_ref().map(|v| v.len()));
        drop(fresh(vec![0u8; MIN_BYTES]));
        assert_eq!(count(), None);
        let linux = cfg!(target_os = "linux");
        prefaulted(|| {
            let v = fresh(vec![0u8; MIN_BYTES]);
            let small = fresh(vec![0u8; MIN_BYTES - 1]);
            assert_eq!(count(), Some(linux as usize), "one helper, for the large buffer");
            prefaulted(|| drop(fresh(vec![0u32; MIN_BYTES / 4])));
            // The inner scope joins the outer one; finished helpers are joined as new ones
            // start, so at most the two are left.
            assert!(count().is_some_and(|n| n <= 2 * linux as usize));
            assert!(v.iter().chain(&small).all(|&b| b == 0));
            // Helpers that are done are joined when the next one starts.
            for _ in 0..3 {
                drop(fresh(vec![0u8; MIN_BYTES]));
            }
            let all_done = || HELPERS.with(|h| h.borrow().as_ref().is_some_and(|v| v.iter().all(|j| j.is_finished())));
            let t = std::time::Instant::now();
            while !all_done() && t.elapsed() < std::time::Duration::from_secs(30) {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            drop(fresh(vec![0u8; MIN_BYTES]));
            assert_eq!(count(), Some(linux as usize), "only the new helper is left");
        });
        assert_eq!(count(), None);
    }

    /// What `skeleton_ahead` takes into the pool is what the skeleton then takes out of it,
    /// and the skeleton is the same as without it.
    #[test]
    fn buffers_taken_ahead_are_the_skeletons_and_change_nothing() {
        use crate::{pool, Options, Skeleton};
        let (w, h) = (900, 700);
        let labels: Vec<i32> = (0..w * h).map(|k| (((k % w) / 50 + (k / w) / 40) % 5 == 0) as i32).collect();
        let compute = || Skeleton::compute_without_steps(crate::grid::Grid::from_labels(&labels, w, h).unwrap(), Options::default(), 4.0);
        pool::release();
        let plain = compute();
        pool::release();
        FRESH.with(|f| f.set(0));
        let plain_fresh = {
            let sk = compute();
            drop(sk);
            FRESH.with(|f| f.replace(0))
        };
        pool::release();
        let (held, fresh_bytes, ahead) = prefaulted(|| {
            skeleton_ahead(w, h);
            let held = pool::held();
            let sk = compute();
            (held, FRESH.with(|f| f.get()), sk)
        });
        assert!(held > 0, "buffers were taken ahead");
        // Only the labels (left to fault where written) come fresh.
        assert!(fresh_bytes * 4 < plain_fresh, "{fresh_bytes} bytes fresh with buffers taken ahead, {plain_fresh} without");
        assert_eq!((&ahead.graph.pos, ahead.pathgraph().edges.len()), (&plain.graph.pos, plain.pathgraph().edges.len()));
        // Outside a prefaulted scope nothing is taken.
        drop((plain, ahead));
        pool::release();
        skeleton_ahead(w, h);
        assert_eq!(pool::held(), 0);
    }
}
