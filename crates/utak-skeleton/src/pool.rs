//! Large buffers kept across calls on the same thread.
//!
//! A skeleton of an `n`-cell image needs about 32 bytes per cell in a dozen arrays (labels,
//! heights, contacts, ridge masks, the thinning's state and order). Freshly allocated, every
//! page of them is a page fault when first written; freed, the C allocator hands most of them
//! back to the system (heap trimming, and `munmap` above its mmap threshold). On the machines
//! measured this cost about a third of the whole job. So the arrays come from, and return to,
//! a small per-thread pool: a skeleton dropped on a thread gives its buffers to the next one
//! computed there.
//!
//! What it holds: at most [`limit`] bytes in all threads together (1 GiB by default; a
//! 4096² skeleton uses about 530 MB), in at most eight buffers of each element type per
//! thread, none under 64 KiB. [`release`] frees the calling thread's at once, and a thread's
//! go when it ends; [`set_limit`]`(0)` turns the pool off.
//!
//! ```
//! use utak_skeleton::{pool, Skeleton, Options};
//! let sk = Skeleton::compute_labels(&vec![0; 256 * 256], 256, 256, Options::default()).unwrap();
//! drop(sk);
//! assert!(pool::held() > 0); // the next skeleton on this thread reuses these
//! pool::release();
//! assert_eq!(pool::held(), 0);
//! ```
use std::cell::{Cell, RefCell};
use std::sync::atomic::{AtomicUsize, Ordering};

static LIMIT: AtomicUsize = AtomicUsize::new(1 << 30);
/// Buffers smaller than this are simply freed: they cost few page faults.
const MIN_BYTES: usize = 1 << 16;
/// Buffers kept per element type: more than one skeleton uses of any type.
const PER_TYPE: usize = 8;

/// Bytes held by the pools of all threads.
static HELD_ALL: AtomicUsize = AtomicUsize::new(0);

/// Bytes held by this thread's pools; what is left of them when the thread ends (its pools
/// are freed then) comes off the total.
struct Held(Cell<usize>);

impl Drop for Held {
    fn drop(&mut self) {
        HELD_ALL.fetch_sub(self.0.get(), Ordering::Relaxed);
    }
}

thread_local! {
    static HELD: Held = const { Held(Cell::new(0)) };
}

/// An element type with a pool of its own.
pub trait Pooled: Copy + 'static {
    /// Run `f` on this thread's pool of buffers of this type (`None` while the thread's
    /// storage is being torn down).
    fn with_pool<R>(f: impl FnOnce(&mut Vec<Vec<Self>>) -> R) -> Option<R>;
}

macro_rules! pooled {
    ($($t:ty),*) => {$(
        impl Pooled for $t {
            fn with_pool<R>(f: impl FnOnce(&mut Vec<Vec<Self>>) -> R) -> Option<R> {
                thread_local! {
                    static POOL: RefCell<Vec<Vec<$t>>> = const { RefCell::new(Vec::new()) };
                }
                POOL.try_with(|p| f(&mut p.borrow_mut())).ok()
            }
        }
    )*};
}

pooled!(u8, u16, u32, i32, f64, bool, crate::arith::Exact);

fn bytes<T>(v: &Vec<T>) -> usize {
    v.capacity() * std::mem::size_of::<T>()
}

fn add_held(d: isize) {
    if HELD.try_with(|h| h.0.set((h.0.get() as isize + d) as usize)).is_ok() {
        if d >= 0 {
            HELD_ALL.fetch_add(d as usize, Ordering::Relaxed);
        } else {
            HELD_ALL.fetch_sub(d.unsigned_abs(), Ordering::Relaxed);
        }
    }
}

/// The smallest pooled buffer of at least `n` elements, out of the pool.
fn best_fit<T: Pooled>(n: usize) -> Option<Vec<T>> {
    T::with_pool(|p| {
        let best = (0..p.len()).filter(|&k| p[k].capacity() >= n).min_by_key(|&k| p[k].capacity());
        best.map(|k| p.swap_remove(k))
    })
    .flatten()
}

/// A vector of `n` copies of `fill`, in a pooled buffer when one is large enough (the
/// smallest such), else freshly allocated.
pub(crate) fn take<T: Pooled>(n: usize, fill: T) -> Vec<T> {
    match best_fit::<T>(n) {
        Some(mut v) => {
            add_held(-(bytes(&v) as isize));
            v.clear();
            v.resize(n, fill);
            v
        }
        None => crate::prefault::fresh(vec![fill; n]),
    }
}

/// A vector of `n` elements for a caller that writes every element before reading it: a
/// pooled buffer keeps its old contents (valid values of `T`, only stale), which spares
/// [`take`]'s fill; a fresh one is zeroed by the allocator.
pub(crate) fn take_stale<T: Pooled + Default>(n: usize) -> Vec<T> {
    match best_fit::<T>(n) {
        Some(mut v) => {
            add_held(-(bytes(&v) as isize));
            if v.len() >= n {
                v.truncate(n);
            } else {
                v.resize(n, T::default());
            }
            v
        }
        None => crate::prefault::fresh(vec![T::default(); n]),
    }
}

/// Make this thread's pool hold `count` buffers of `T` of at least `n` elements (and less
/// than `2n`, so that a buffer kept for a larger request is not counted): fresh ones, zeroed
/// by the allocator, are added, and their byte ranges pushed on `fresh`.
pub(crate) fn reserve<T: Pooled + Default>(n: usize, count: usize, fresh: &mut Vec<(usize, usize)>) {
    let fits = |v: &Vec<T>| v.capacity() >= n && v.capacity() < 2 * n.max(1);
    let have = T::with_pool(|p| p.iter().filter(|v| fits(v)).count()).unwrap_or(count);
    for _ in have..count {
        let v = vec![T::default(); n];
        fresh.push((v.as_ptr() as usize, bytes(&v)));
        give(v);
    }
}

/// Give a buffer back to this thread's pool (or free it: small, over the limit, or the
/// pool of its type full, in which case the smallest buffer goes).
pub(crate) fn give<T: Pooled>(v: Vec<T>) {
    let b = bytes(&v);
    if b < MIN_BYTES || HELD_ALL.load(Ordering::Relaxed).saturating_add(b) > limit() {
        return;
    }
    let dropped = T::with_pool(|p| {
        p.push(v);
        if p.len() > PER_TYPE {
            let k = (0..p.len()).min_by_key(|&k| p[k].capacity()).expect("not empty");
            let small = p.swap_remove(k);
            return bytes(&small);
        }
        0
    });
    if let Some(d) = dropped {
        add_held(b as isize - d as isize);
    }
}

/// Bytes held by this thread's pool (the limit is on all threads' together).
///
/// ```
/// utak_skeleton::pool::release();
/// assert_eq!(utak_skeleton::pool::held(), 0);
/// ```
pub fn held() -> usize {
    HELD.try_with(|h| h.0.get()).unwrap_or(0)
}

/// Bytes held by the pools of all threads together (what [`limit`] bounds).
///
/// ```
/// use utak_skeleton::{pool, Skeleton, Options};
/// // A thread's buffers are freed when it ends.
/// std::thread::spawn(|| {
///     drop(Skeleton::compute_labels(&vec![0; 300 * 300], 300, 300, Options::default()).unwrap());
///     assert!(pool::held() > 0 && pool::held_all() >= pool::held());
/// })
/// .join()
/// .unwrap();
/// assert_eq!(pool::held_all(), pool::held());
/// ```
pub fn held_all() -> usize {
    HELD_ALL.load(Ordering::Relaxed)
}

/// Free every buffer held by this thread's pool.
///
/// ```
/// utak_skeleton::pool::release();
/// ```
pub fn release() {
    fn clear<T: Pooled>() {
        T::with_pool(|p| p.clear());
    }
    clear::<u8>();
    clear::<u16>();
    clear::<u32>();
    clear::<i32>();
    clear::<f64>();
    clear::<bool>();
    clear::<crate::arith::Exact>();
    add_held(-(held() as isize));
}

/// The most bytes the pools of all threads may hold together (buffers already held stay).
///
/// ```
/// let old = utak_skeleton::pool::limit();
/// utak_skeleton::pool::set_limit(0); // no pooling
/// assert_eq!(utak_skeleton::pool::limit(), 0);
/// utak_skeleton::pool::set_limit(old);
/// ```
pub fn set_limit(bytes: usize) {
    LIMIT.store(bytes, Ordering::Relaxed);
}

/// The current limit of [`set_limit`].
///
/// ```
/// assert!(utak_skeleton::pool::limit() <= usize::MAX);
/// ```
pub fn limit() -> usize {
    LIMIT.load(Ordering::Relaxed)
}
