;; Object A to the goal region with the left arm; B stands next to A (the paper's Example 1 in
;; miniature: once geometric reasoning finds that B blocks the grasp of A, it adds (iscrit b qa) and
;; B must be moved away first).
(define (problem tabletop-two-objects)
  (:domain tabletop)
  (:objects a b - obj
            pa pb pgoal paway - pos
            home-l qa qb qgoal qaway - conf-robleft
            home-r qr - conf-robright)
  (:init (at larm home-l) (at rarm home-r) (handempty larm) (handempty rarm)
         (on-surface a pa qa) (on-surface b pb qb) (clear a) (clear b))
  (:goal (on-surface a pgoal qgoal)))
