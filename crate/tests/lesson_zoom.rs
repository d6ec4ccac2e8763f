//! A lesson's zoom shows the events it is about: the payload lesson's mass step and the
//! disturbance lesson's 1 V step lie inside the view the page zooms on
//! (`Lesson::view_s`), which still contains the window the claim is judged over.
//! (The windows themselves, [5.5, 11] s and [1.5, 2.57] s, start after the events.)

use arclab::teach::lesson_list::{lesson, LESSONS};

#[test]
fn every_zoom_contains_its_events_and_its_window() {
    for l in LESSONS {
        let events = l.events_s().expect("events");
        let Some([w0, w1]) = l.window_s else { continue };
        let [v0, v1] = l.view_s().expect("view").expect("a window has a view");
        assert!(v0 <= w0 && v1 >= w1, "{}: view {v0}..{v1} holds the window {w0}..{w1}", l.id);
        for t in events {
            assert!(v0 < t && t < v1, "{}: the event at {t} s is inside the zoom {v0}..{v1}", l.id);
        }
    }
}

#[test]
fn the_events_are_read_from_the_rig() {
    let payload = lesson("payload-adaptation").unwrap();
    assert_eq!(payload.events_s().unwrap(), vec![2.75]);
    let [v0, _] = payload.view_s().unwrap().unwrap();
    assert!(v0 < 2.75 && payload.window_s.unwrap()[0] > 2.75, "the window alone would cut the step out");
    let dist = lesson("disturbance-rejection").unwrap();
    assert_eq!(dist.events_s().unwrap(), vec![0.5]);
    assert!(dist.view_s().unwrap().unwrap()[0] < 0.5);
    // A lesson without a step: its zoom is its window.
    let friction = lesson("low-speed-friction").unwrap();
    assert!(friction.events_s().unwrap().is_empty());
    assert_eq!(friction.view_s().unwrap(), friction.window_s);
}
