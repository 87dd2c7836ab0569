//! Statics that the FMU runtime frees when the library is unloaded.
//!
//! An importer that loads, uses and unloads an FMU (`dlclose`) again and again would lose the
//! memory of every lazily built static (the model descriptions, the instance registry's
//! buffer) at each unload, since nothing frees a static. [`UnloadCell`] holds such a value on
//! the heap and [`release_all`] frees them; the runtime build registers it in `.fini_array`,
//! so it runs at `dlclose` (and at process exit), and only when no instance is alive: with an
//! instance alive (an importer unloading without `fmi2FreeInstance`, or exiting while another
//! thread still simulates) nothing is freed, so no call can meet freed data.

use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::Mutex;

/// A lazily built value with a `'static` address that [`release_all`] can free.
pub struct UnloadCell<T: Send + Sync + 'static> {
    ptr: AtomicPtr<T>,
    init: fn() -> T,
    lock: Mutex<()>,
}

type Releaser = unsafe fn();

static RELEASERS: Mutex<Vec<Releaser>> = Mutex::new(Vec::new());

impl<T: Send + Sync + 'static> UnloadCell<T> {
    pub const fn new(init: fn() -> T) -> Self {
        UnloadCell {
            ptr: AtomicPtr::new(std::ptr::null_mut()),
            init,
            lock: Mutex::new(()),
        }
    }

    /// The value, built on first use. `release` must be a function freeing this very cell
    /// (`|| unsafe { CELL.release() }`); it is registered with [`release_all`]. The built case is
    /// one atomic load, inlined into the caller (models ask for their tables on every step).
    #[inline(always)]
    pub fn get(&'static self, release: Releaser) -> &'static T {
        let p = self.ptr.load(Ordering::Acquire);
        if !p.is_null() {
            return unsafe { &*p };
        }
        self.build(release)
    }

    #[cold]
    #[inline(never)]
    fn build(&'static self, release: Releaser) -> &'static T {
        let _g = self.lock.lock().unwrap_or_else(|e| e.into_inner());
        let p = self.ptr.load(Ordering::Acquire);
        if !p.is_null() {
            return unsafe { &*p };
        }
        let b = Box::into_raw(Box::new((self.init)()));
        self.ptr.store(b, Ordering::Release);
        RELEASERS
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(release);
        unsafe { &*b }
    }

    /// Frees the value.
    ///
    /// # Safety
    /// No reference obtained from [`Self::get`] may be used afterwards.
    pub unsafe fn release(&self) {
        let p = self.ptr.swap(std::ptr::null_mut(), Ordering::AcqRel);
        if !p.is_null() {
            drop(Box::from_raw(p));
        }
    }
}

/// Frees every [`UnloadCell`] built so far.
///
/// # Safety
/// No reference into them may be used afterwards: call only when no instance is alive and
/// the library is going away.
pub unsafe fn release_all() {
    let list = std::mem::take(&mut *RELEASERS.lock().unwrap_or_else(|e| e.into_inner()));
    for r in list {
        r();
    }
}
