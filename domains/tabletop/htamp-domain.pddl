;; The tabletop domain as the HTAMP planner (src/tamp) grounds it: the action templates of Akbari,
;; Lagriffoul and Rosell, section 4.2 (Move, MoveHolding, PickUp, PutDown), with the iscrit / unreach /
;; infeas predicates that HTAMP adds to states during search (dynamic predicates). Differences from
;; domain.pddl, so that problems with 40 objects ground small:
;;  * static (arm-conf ?r ?q) and (grasp-conf ?r ?q ?o ?p) say which configuration symbols an arm uses and
;;    which configuration grasps which object at which position (the ConfRobLeft / ConfRobRight typing of
;;    the paper, and the position a configuration was sampled for);
;;  * on-surface is (on-surface ?o ?p): the grasp configuration follows from grasp-conf;
;;  * an arm moves from its home configuration (retreat brings it back; putdown ends there, as the
;;    executed plan does: release, back off, return home), so Move grounds linearly in the configurations;
;;  * putdown needs the object to have been moved (picked-from), so it cannot clear isCrit in place;
;;  * an arm moves only to a configuration that grasps an object standing where it grasps it: an arm
;;    waiting at an empty hand-over spot stands in the way of the arm bringing the object there;
;;  * stacking (the paper's Stack / UnStack): a position symbol may stand for "on top of object ?b while ?b
;;    is at its position ?pb" (static (stack-pos ?p ?b ?pb), (stack-slot ?p)); (covered ?b) while something
;;    stands on ?b, and neither pickup nor unstack takes a covered object;
;;  * zones: the one-object regions both arms reach (the hand-over region); (in-zone ?p ?z) for the
;;    positions in it, (zone-full ?z) while an object stands there, so objects take turns in it.
;;  Problems without stack positions or zones (clutter, pick-and-place) ground exactly as without them:
;;  the new atoms are constant there and compiled away.
(define (domain tabletop-htamp)
  (:requirements :adl :typing)
  (:types arm obj pos conf zone - object)
  (:constants larm rarm - arm home-l home-r - conf)
  (:predicates
    (at ?r - arm ?q - conf)
    (handempty ?r - arm)
    (holding ?r - arm ?o - obj ?q - conf ?p - pos)
    (on-surface ?o - obj ?p - pos)
    (picked-from ?o - obj ?p - pos)
    (arm-conf ?r - arm ?q - conf)
    (grasp-conf ?r - arm ?q - conf ?o - obj ?p - pos)
    (home ?r - arm ?q - conf)
    (iscrit ?o - obj ?q - conf)
    (unreach ?r - arm ?q - conf)
    (infeas ?p - pos ?o - obj)
    (stack-slot ?p - pos)
    (stack-pos ?p - pos ?b - obj ?pb - pos)
    (covered ?b - obj)
    (in-zone ?p - pos ?z - zone)
    (zone-full ?z - zone))

  (:action move
    :parameters (?r - arm ?h ?q2 - conf)
    :precondition (and (home ?r ?h) (at ?r ?h) (handempty ?r) (arm-conf ?r ?q2) (not (unreach ?r ?q2))
                       (forall (?o - obj) (not (iscrit ?o ?q2)))
                       (forall (?o - obj ?p - pos) (imply (grasp-conf ?r ?q2 ?o ?p) (on-surface ?o ?p))))
    :effect (and (not (at ?r ?h)) (at ?r ?q2)))

  (:action retreat
    :parameters (?r - arm ?q ?h - conf)
    :precondition (and (home ?r ?h) (at ?r ?q) (handempty ?r) (arm-conf ?r ?q))
    :effect (and (not (at ?r ?q)) (at ?r ?h)))

  (:action pickup
    :parameters (?r - arm ?o - obj ?q - conf ?p - pos)
    :precondition (and (at ?r ?q) (handempty ?r) (on-surface ?o ?p) (grasp-conf ?r ?q ?o ?p)
                       (not (stack-slot ?p)) (not (covered ?o)))
    :effect (and (holding ?r ?o ?q ?p) (picked-from ?o ?p) (not (handempty ?r)) (not (on-surface ?o ?p))
                 (forall (?z - zone) (when (in-zone ?p ?z) (not (zone-full ?z))))))

  (:action moveholding
    :parameters (?r - arm ?o - obj ?q ?q2 - conf ?p ?p2 - pos)
    :precondition (and (at ?r ?q) (holding ?r ?o ?q ?p) (grasp-conf ?r ?q2 ?o ?p2) (not (= ?p ?p2))
                       (not (infeas ?p2 ?o)) (not (unreach ?r ?q2))
                       (forall (?o2 - obj) (not (iscrit ?o2 ?q2))))
    :effect (and (not (at ?r ?q)) (at ?r ?q2) (not (holding ?r ?o ?q ?p)) (holding ?r ?o ?q2 ?p2)))

  (:action putdown
    :parameters (?r - arm ?o - obj ?q ?h - conf ?p - pos)
    :precondition (and (holding ?r ?o ?q ?p) (home ?r ?h) (not (picked-from ?o ?p)) (not (stack-slot ?p))
                       (forall (?z - zone) (imply (in-zone ?p ?z) (not (zone-full ?z)))))
    :effect (and (handempty ?r) (on-surface ?o ?p) (not (holding ?r ?o ?q ?p)) (not (at ?r ?q)) (at ?r ?h)
                 (forall (?p3 - pos) (not (picked-from ?o ?p3)))
                 (forall (?q3 - conf) (not (iscrit ?o ?q3)))
                 (forall (?z - zone) (when (in-zone ?p ?z) (zone-full ?z)))))

  ;; Stack (paper section 4.2): put the held object down on top of ?b, which stands at ?pb and is clear.
  ;; Parameters as putdown's, then the bottom object and its position.
  (:action stack
    :parameters (?r - arm ?o - obj ?q ?h - conf ?p - pos ?b - obj ?pb - pos)
    :precondition (and (holding ?r ?o ?q ?p) (home ?r ?h) (not (picked-from ?o ?p)) (stack-pos ?p ?b ?pb)
                       (on-surface ?b ?pb) (not (covered ?b)))
    :effect (and (handempty ?r) (on-surface ?o ?p) (covered ?b) (not (holding ?r ?o ?q ?p)) (not (at ?r ?q))
                 (at ?r ?h)
                 (forall (?p3 - pos) (not (picked-from ?o ?p3)))
                 (forall (?q3 - conf) (not (iscrit ?o ?q3)))))

  ;; UnStack: pick a clear object off the top of ?b. Parameters as pickup's, then the bottom and its position.
  (:action unstack
    :parameters (?r - arm ?o - obj ?q - conf ?p - pos ?b - obj ?pb - pos)
    :precondition (and (at ?r ?q) (handempty ?r) (on-surface ?o ?p) (grasp-conf ?r ?q ?o ?p) (stack-pos ?p ?b ?pb)
                       (not (covered ?o)))
    :effect (and (holding ?r ?o ?q ?p) (picked-from ?o ?p) (not (handempty ?r)) (not (on-surface ?o ?p))
                 (not (covered ?b)))))
