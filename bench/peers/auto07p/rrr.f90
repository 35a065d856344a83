!----------------------------------------------------------------------
! rrr.f90: the boundary system of the planar RRR arm (the paper's eq. 6)
! written as an AUTO-07p algebraic problem (IPS=0), for the AUTO peer of
! Frontier's benchmarks (issue 6).
!
! Unknowns of the boundary system: (u1, u2, v1, v2, v3, xi1, xi2), 6 equations
!   RW1 = u1 - (l1 cos t1 + l2 cos t2 + l3 cos t3)
!   RW2 = u2 - (l1 sin t1 + l2 sin t2 + l3 sin t3)
!   d(RW . xi)/dv_j = 0, j = 1..3          ((R_v)^T xi = 0)
!   xi1^2 + xi2^2 - 1 = 0
! with t1 = pi/3 sin v1, t2 = t1 + pi/3 sin v2, t3 = t2 + pi/3 sin v3 and
! l = (4, 2, 1).  AUTO wants NDIM states and a free parameter: u1 is the
! continuation parameter PAR(1), the state is U = (u2, v1, v2, v3, xi1, xi2).
! Which unknown is the parameter does not matter to pseudo-arclength
! continuation (branches on which u1 stays constant are followed as well).
!
! The Jacobian is analytic (JAC=1): AUTO's default finite differences would
! cap the accuracy of the tangents and of the branch-point location, and the
! comparison is made at a 1e-10 residual.
!
! PVLS (called by AUTO on every converged point) copies the state into the
! monitor parameters PAR(2..7) = (u2, v1, v2, v3, xi1, xi2): AUTO's b-file then
! lists all seven unknowns at every step, and the driver can stop a branch with
! UZSTOP once a joint variable has left the fundamental domain [-pi/2, pi/2] of
! the v -> pi - v symmetry.  PVLS also writes every point it is called on, at
! full precision, to fort.71: AUTO's b- and s-files hold 11 significant
! digits, and the rounding alone leaves residuals near 1e-10, the tolerance
! being measured.
!----------------------------------------------------------------------

MODULE rrr_model
  IMPLICIT NONE
  DOUBLE PRECISION, PARAMETER :: PI = 3.14159265358979323846264338327950288D0
  DOUBLE PRECISION, PARAMETER :: R = PI / 3.0D0      ! joint range: theta = r sin v
  DOUBLE PRECISION, PARAMETER :: L(3) = (/ 4.0D0, 2.0D0, 1.0D0 /)
CONTAINS
  ! The boundary residual and, if WANTJ, its 6x7 Jacobian with respect to
  ! X = (u1, u2, v1, v2, v3, xi1, xi2).  S(j) and C(j) are the sums of
  ! l_i sin t_i and l_i cos t_i over the links i >= j (the links moved by joint j).
  SUBROUTINE boundary(X, F, J, WANTJ)
    DOUBLE PRECISION, INTENT(IN) :: X(7)
    DOUBLE PRECISION, INTENT(OUT) :: F(6), J(6,7)
    LOGICAL, INTENT(IN) :: WANTJ
    DOUBLE PRECISION :: v(3), xi(2), t(3), c(3), dc(3), S(3), CC(3), G(3)
    INTEGER :: i, k, m
    v = X(3:5)
    xi = X(6:7)
    c = R * COS(v)          ! d theta_j / d v_j
    dc = -R * SIN(v)
    t(1) = R * SIN(v(1))
    t(2) = t(1) + R * SIN(v(2))
    t(3) = t(2) + R * SIN(v(3))
    S(3) = L(3) * SIN(t(3))
    CC(3) = L(3) * COS(t(3))
    DO i = 2, 1, -1
      S(i) = S(i+1) + L(i) * SIN(t(i))
      CC(i) = CC(i+1) + L(i) * COS(t(i))
    END DO
    F(1) = X(1) - CC(1)
    F(2) = X(2) - S(1)
    ! d(RW . xi)/dv_j = c_j (xi1 S_j - xi2 C_j)
    G = xi(1) * S - xi(2) * CC
    F(3:5) = c * G
    F(6) = xi(1)**2 + xi(2)**2 - 1.0D0
    IF (.NOT. WANTJ) RETURN
    J = 0.0D0
    J(1,1) = 1.0D0
    J(2,2) = 1.0D0
    DO k = 1, 3
      J(1,2+k) = c(k) * S(k)
      J(2,2+k) = -c(k) * CC(k)
    END DO
    ! dS_j/dv_k = c_k C_max(j,k), dC_j/dv_k = -c_k S_max(j,k)
    DO i = 1, 3
      DO k = 1, 3
        m = MAX(i, k)
        J(2+i,2+k) = c(i) * c(k) * (xi(1) * CC(m) + xi(2) * S(m))
      END DO
      J(2+i,2+i) = J(2+i,2+i) + dc(i) * G(i)
      J(2+i,6) = c(i) * S(i)
      J(2+i,7) = -c(i) * CC(i)
    END DO
    J(6,6) = 2.0D0 * xi(1)
    J(6,7) = 2.0D0 * xi(2)
  END SUBROUTINE boundary
END MODULE rrr_model

SUBROUTINE FUNC(NDIM, U, ICP, PAR, IJAC, F, DFDU, DFDP)
  USE rrr_model
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM,NDIM), DFDP(NDIM,*)
  DOUBLE PRECISION :: X(7), J(6,7)
  X(1) = PAR(1)
  X(2:7) = U(1:6)
  CALL boundary(X, F, J, IJAC /= 0)
  IF (IJAC == 0) RETURN
  DFDU(1:6,1:6) = J(:,2:7)
  IF (IJAC == 1) RETURN
  ! Only PAR(1) enters the equations; PAR(2..7) are monitors.
  DFDP(1:6,1:7) = 0.0D0
  DFDP(1:6,1) = J(:,1)
END SUBROUTINE FUNC

SUBROUTINE STPNT(NDIM, U, PAR, T)
  ! The fully extended arm, (u, v, xi) = (7, 0, 0, 0, 0, 1, 0): it solves the
  ! boundary system exactly and is a regular point of it (the smallest singular
  ! value of the 6x7 Jacobian is 0.62), so AUTO starts there directly.
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  PAR(1) = 7.0D0
  U(1:6) = (/ 0.0D0, 0.0D0, 0.0D0, 0.0D0, 1.0D0, 0.0D0 /)
  PAR(2:7) = U(1:6)
END SUBROUTINE STPNT

SUBROUTINE PVLS(NDIM, U, PAR)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: PAR(*)
  LOGICAL, SAVE :: opened = .FALSE.
  PAR(2:7) = U(1:6)
  IF (.NOT. opened) THEN
    OPEN(UNIT=71, FILE='fort.71', STATUS='REPLACE', ACTION='WRITE')
    opened = .TRUE.
  END IF
  WRITE(71, '(7ES25.16E3)') PAR(1), U(1:6)
END SUBROUTINE PVLS

SUBROUTINE BCND
END SUBROUTINE BCND

SUBROUTINE ICND
END SUBROUTINE ICND

SUBROUTINE FOPT
END SUBROUTINE FOPT
